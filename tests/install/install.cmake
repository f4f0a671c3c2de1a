# `cmake --install` into a new prefix, then runs and a fit from another folder (15 s wall, 5 s of CPU
# on the 2-core VM): the binary finds the prefix's scripts and data, and a binary outside the source
# tree finds the source tree's. Label install: the sanitizer builds leave it out.
add_test(NAME Install.RunsFromAnyFolder
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/install_test.sh ${PROJECT_BINARY_DIR} "${DEMCP_PYTHON_DEFAULT}")
set_tests_properties(Install.RunsFromAnyFolder PROPERTIES LABELS install)
