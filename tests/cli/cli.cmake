# Cli.ManyBodyFit* run a many-body fit and a probe (about a minute in Release): the sanitizer builds
# leave them out by name (scripts/test_sanitizers.sh).
demcp_add_test(test_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cli.cpp LIBS demcp_config LABEL cli)
add_dependencies(test_cli demcp)
