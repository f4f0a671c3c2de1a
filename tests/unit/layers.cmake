# The folder layering: no cycle in the components' links, no include a component does not declare.
add_test(NAME layers.folder_includes_follow_declared_links
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/src/demcp -DGRAPH=${PROJECT_BINARY_DIR}/demcp_components.txt
          -P ${CMAKE_CURRENT_LIST_DIR}/layers/check_layers.cmake)
set_tests_properties(layers.folder_includes_follow_declared_links PROPERTIES LABELS unit)
