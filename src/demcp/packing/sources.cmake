# Sources of src/demcp/packing (paths relative to src/).
list(APPEND DEMCP_SOURCES)
