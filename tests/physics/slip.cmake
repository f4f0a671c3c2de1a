demcp_add_test(test_slip_validation SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_slip_validation.cpp LIBS demcp_simulation
  LABEL long)
