demcp_add_test(test_process SOURCES ${CMAKE_CURRENT_LIST_DIR}/util/test_process.cpp LIBS demcp_util)
demcp_add_test(test_locations SOURCES ${CMAKE_CURRENT_LIST_DIR}/util/test_locations.cpp LIBS demcp_util)
