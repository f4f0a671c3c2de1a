include(GoogleTest)
# demcp_add_test(NAME SOURCE...): one GoogleTest executable per law or concern.
function(demcp_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE demcp_lib GTest::gtest_main)
  demcp_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
    ENVIRONMENT "DEMCP_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared")
endfunction()
# Each area keeps its own list of tests.
foreach(area core util config packing crystal bonds manybody neighbor dynamics loading analysis io backend cli)
  include(${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}.cmake OPTIONAL)
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/physics/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/invariants/tests.cmake OPTIONAL)
