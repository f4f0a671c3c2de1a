demcp_add_test(test_anisotropy SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_anisotropy.cpp LIBS demcp_simulation
  LABEL long)
