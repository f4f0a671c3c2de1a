# The run's step budget, fracture test, blow-up bounds and resume bookkeeping (simulation/run_limits.hpp,
# run_checks.hpp, run_resume.hpp).
demcp_add_test(test_run_limits SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_run_limits.cpp LIBS demcp_simulation)
