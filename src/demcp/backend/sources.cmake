# Sources of src/demcp/backend (paths relative to src/).
list(APPEND DEMCP_SOURCES)
