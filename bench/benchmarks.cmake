# Google Benchmark micro-benchmarks (docs/performance.md): the stages of the step, the network build,
# the many-body and strain kernels, the whole step, a checkpoint against a step of the default
# dog-bone, and the machine's bandwidth and FLOP/s limits.
add_executable(demcp_microbench
  ${CMAKE_CURRENT_LIST_DIR}/bench_kernels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench_machine.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bench_checkpoint.cpp)
target_link_libraries(demcp_microbench PRIVATE demcp_lib benchmark::benchmark_main)
demcp_target_options(demcp_microbench)
