demcp_add_test(test_process SOURCES ${CMAKE_CURRENT_LIST_DIR}/util/test_process.cpp LIBS demcp_util)
