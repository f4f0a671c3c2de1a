# Cli.PaperCasesOneAndThreeFailAsThePaperFound runs two full dog-bone tests (minutes): the sanitizer
# builds leave it out by name (scripts/test_sanitizers.sh).
demcp_add_test(test_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cli.cpp LIBS demcp_config LABEL cli)
add_dependencies(test_cli demcp)
