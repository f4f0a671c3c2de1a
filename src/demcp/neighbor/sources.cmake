# Sources of src/demcp/neighbor (paths relative to src/).
list(APPEND DEMCP_SOURCES)
