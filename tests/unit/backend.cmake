demcp_add_test(test_bond_loop SOURCES ${CMAKE_CURRENT_LIST_DIR}/backend/test_bond_loop.cpp LIBS demcp_dynamics demcp_packing)
demcp_add_test(test_threads SOURCES ${CMAKE_CURRENT_LIST_DIR}/backend/test_threads.cpp LIBS demcp_backend)
