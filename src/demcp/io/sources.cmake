# Sources of src/demcp/io (paths relative to src/).
list(APPEND DEMCP_SOURCES)
