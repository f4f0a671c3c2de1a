# Sources of src/demcp/bonds (paths relative to src/).
list(APPEND DEMCP_SOURCES)
