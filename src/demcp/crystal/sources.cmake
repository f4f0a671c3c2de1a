# Sources of src/demcp/crystal (paths relative to src/).
list(APPEND DEMCP_SOURCES)
