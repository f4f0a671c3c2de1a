# Sources of src/demcp/core (paths relative to src/).
list(APPEND DEMCP_SOURCES)
