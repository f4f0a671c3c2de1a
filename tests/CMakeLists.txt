include(GoogleTest)
# demcp_add_test(NAME SOURCES a.cpp ... LIBS demcp_x ... [LABEL l] [COST s]): one GoogleTest executable
# per law or concern. COST: about the seconds its longest test takes, so that `ctest -j` starts it
# first (without it, in declaration order, the longest test can start last and run alone). Its CTest label (ctest -L/-LE): unit (the default), cli, physics, long (physics that
# takes minutes in Release: not built with -DDEMCP_LONG_TESTS=OFF, as the sanitizer builds do), soak.
# DEMCP_TEST_LABELS: build only the tests of these labels (e.g. "unit;cli" for the sanitizer builds,
# which run only those: the others would only be compiled).
option(DEMCP_LONG_TESTS "Build the tests labelled long" ON)
set(DEMCP_TEST_LABELS "" CACHE STRING "Build only the tests with these labels (default: all)")
function(demcp_add_test name)
  cmake_parse_arguments(T "" "LABEL;COST" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  if(T_LABEL STREQUAL "long" AND NOT DEMCP_LONG_TESTS)
    return()
  endif()
  if(DEMCP_TEST_LABELS AND NOT T_LABEL IN_LIST DEMCP_TEST_LABELS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  demcp_target_options(${name})
  target_compile_definitions(${name} PRIVATE DEMCP_TEST_BINARY="$<TARGET_FILE:demcp>")
  # A sanitized demcp runs tens of times slower (ASan + UBSan: 40 times on a 75 000-bond run): the
  # tests' time limits for a run (run_demcp_within) stretch by this factor there.
  if(DEMCP_SANITIZE)
    target_compile_definitions(${name} PRIVATE DEMCP_TIME_LIMIT_SCALE=5)
  endif()
  if(T_LABEL STREQUAL "cli")
    add_dependencies(${name} demcp)  # the cli tests run the binary
  endif()
  # ctest -j runs one test per core: the minutes-long tests on several threads each would only
  # oversubscribe the cores (the thread-count checks among them set their threads themselves).
  set(threads "")
  if(T_LABEL STREQUAL "long")
    set(threads "OMP_NUM_THREADS=set:1")
  endif()
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL} COST ${T_COST}
    ENVIRONMENT "DEMCP_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ENVIRONMENT_MODIFICATION "${threads}")
endfunction()
# Each area keeps its own list of tests in tests/<kind>/<area>.cmake.
file(GLOB _test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
list(SORT _test_lists)
foreach(list_file ${_test_lists})
  include(${list_file})
endforeach()
