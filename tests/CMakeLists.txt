include(GoogleTest)
# demcp_add_test(NAME SOURCES a.cpp ... LIBS demcp_x ... [LABELS l ...]): one GoogleTest executable per
# law or concern, labelled `unit` unless LABELS says otherwise (`slow`: the minutes-long result tests,
# which sanitizer runs skip with `ctest -LE slow`).
function(demcp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  demcp_target_options(${name})
  target_compile_definitions(${name} PRIVATE DEMCP_TEST_BINARY="$<TARGET_FILE:demcp>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}"
    ENVIRONMENT "DEMCP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
# Each area keeps its own list of tests in tests/<kind>/<area>.cmake.
file(GLOB _test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cmake)
list(SORT _test_lists)
foreach(list_file ${_test_lists})
  include(${list_file})
endforeach()
