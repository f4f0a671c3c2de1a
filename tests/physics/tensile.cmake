# The lateral strain's Poisson ratio against `demcp elastic` and an elastic unload-reload (a few seconds).
demcp_add_test(test_tensile_lateral SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_tensile_lateral.cpp LABEL physics)
add_dependencies(test_tensile_lateral demcp)
