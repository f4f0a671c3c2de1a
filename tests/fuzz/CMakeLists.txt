# libFuzzer targets for the parsers of untrusted files: checkpoints, YAML configs, packing files and
# VTU frames.
# Configure with -DDEMCP_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; run with scripts/run_fuzzers.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DEMCP_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The parsers are instrumented for coverage (fuzzer-no-link) and checked by ASan and UBSan; only the
# fuzz executables link the libFuzzer main.
set(_demcp_fuzz_sanitizers address,undefined)
foreach(library demcp_io demcp_config demcp_packing)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,${_demcp_fuzz_sanitizers}
                                            -fno-omit-frame-pointer -g)
endforeach()

function(demcp_add_fuzzer name library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${_demcp_fuzz_sanitizers} -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${_demcp_fuzz_sanitizers})
  demcp_target_options(${name})
endfunction()

demcp_add_fuzzer(fuzz_checkpoint demcp_io)
demcp_add_fuzzer(fuzz_config demcp_config)
demcp_add_fuzzer(fuzz_packing_file demcp_packing)
demcp_add_fuzzer(fuzz_vtu demcp_io)

# Writes the small valid checkpoint of the seed corpus (run by scripts/run_fuzzers.sh).
add_executable(make_checkpoint_seed make_checkpoint_seed.cpp)
target_link_libraries(make_checkpoint_seed PRIVATE demcp_io)
target_compile_features(make_checkpoint_seed PRIVATE cxx_std_20)
target_link_options(make_checkpoint_seed PRIVATE -fsanitize=${_demcp_fuzz_sanitizers})
demcp_target_options(make_checkpoint_seed)
