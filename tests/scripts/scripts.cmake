# The Python scripts of scripts/, run against the demcp of this build (label cli).
# calibrate_curve.py runs its trials through the Python module.
if(DEMCP_PYTHON_MODULE)
  add_test(NAME Scripts.CalibrateCurve
           COMMAND ${DEMCP_PYTHON_DEFAULT} ${CMAKE_CURRENT_LIST_DIR}/test_calibrate_curve.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scripts.CalibrateCurve PROPERTIES LABELS cli ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
add_test(NAME Scripts.TextureExampleFrame
         COMMAND ${DEMCP_PYTHON_DEFAULT} ${CMAKE_CURRENT_LIST_DIR}/test_texture_example_frame.py $<TARGET_FILE:demcp>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Scripts.TextureExampleFrame PROPERTIES LABELS cli)
