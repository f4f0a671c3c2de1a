demcp_add_test(test_bench_smoke SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench/test_bench_smoke.cpp LIBS demcp_simulation)
