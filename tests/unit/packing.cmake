demcp_add_test(test_packing SOURCES ${CMAKE_CURRENT_LIST_DIR}/packing/test_packing.cpp LIBS demcp_packing)
