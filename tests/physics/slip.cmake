demcp_add_test(test_slip_validation SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_slip_validation.cpp LIBS demcp_simulation
  LABEL long)
if(TARGET test_slip_validation)
  target_compile_definitions(test_slip_validation PRIVATE DEMCP_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
endif()
