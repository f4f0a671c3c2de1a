# Sources of src/demcp/dynamics (paths relative to src/).
list(APPEND DEMCP_SOURCES)
