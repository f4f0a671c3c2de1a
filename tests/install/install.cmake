# `cmake --install` into a new prefix and a run and a fit from another folder (about 15 s, most of it
# the fit): the binary finds the prefix's scripts and data, and a binary outside the source tree finds
# the source tree's.
add_test(NAME Install.RunsFromAnyFolder
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/install_test.sh ${PROJECT_BINARY_DIR} "${DEMCP_PYTHON_DEFAULT}")
set_tests_properties(Install.RunsFromAnyFolder PROPERTIES LABELS install)
