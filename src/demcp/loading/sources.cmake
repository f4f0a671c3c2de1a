# Sources of src/demcp/loading (paths relative to src/).
list(APPEND DEMCP_SOURCES)
