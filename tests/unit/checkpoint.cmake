demcp_add_test(test_checkpoint SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_checkpoint.cpp LIBS demcp_io)
