# The Python module's tests (pytest), run with the interpreter the module was built for and the
# package from the build tree.
if(DEMCP_PYTHON_MODULE)
  file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
  foreach(test_file ${_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DEMCP_SOURCE_DIR=${PROJECT_SOURCE_DIR};DEMCP_TEST_BINARY=$<TARGET_FILE:demcp>")
  endforeach()
endif()
