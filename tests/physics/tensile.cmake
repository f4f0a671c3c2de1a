# The lateral strain's Poisson ratio against `demcp elastic` and an elastic unload-reload (a few seconds).
demcp_add_test(test_tensile_lateral SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_tensile_lateral.cpp LABEL physics)
if(TARGET test_tensile_lateral)  # not built where DEMCP_TEST_LABELS leaves physics out
  add_dependencies(test_tensile_lateral demcp)
endif()
