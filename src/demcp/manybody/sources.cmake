# Sources of src/demcp/manybody (paths relative to src/).
list(APPEND DEMCP_SOURCES)
