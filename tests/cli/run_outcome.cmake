# How a run ends and resumes (exit codes, stop reasons, blow-ups, exact and idempotent resume), and the
# property test over random configurations drawn from the parameter table.
demcp_add_test(test_run_outcome SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_run_outcome.cpp LABEL cli)
demcp_add_test(test_resume_exact SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_resume_exact.cpp LABEL cli)
demcp_add_test(test_property SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_property.cpp LIBS demcp_config LABEL cli)
