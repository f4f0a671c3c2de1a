# Sources of src/demcp/config (paths relative to src/).
list(APPEND DEMCP_SOURCES)
