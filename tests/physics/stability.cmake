demcp_add_test(test_stability SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_stability.cpp LIBS demcp_loading
  LABEL physics)
demcp_add_test(test_static_solver SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_static_solver.cpp LIBS demcp_simulation
  LABEL physics)
