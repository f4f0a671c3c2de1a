# Sources of src/demcp/util (paths relative to src/).
list(APPEND DEMCP_SOURCES)
