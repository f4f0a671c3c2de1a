demcp_add_test(test_manybody_pipeline SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manybody_pipeline.cpp LIBS demcp_loading
  LABEL physics)
demcp_add_test(test_manybody_fit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manybody_fit.cpp LIBS demcp_simulation
  LABEL long)
