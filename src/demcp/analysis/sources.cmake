# Sources of src/demcp/analysis (paths relative to src/).
list(APPEND DEMCP_SOURCES)
