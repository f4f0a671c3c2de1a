demcp_add_test(test_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cli.cpp LIBS demcp_config)
add_dependencies(test_cli demcp)
