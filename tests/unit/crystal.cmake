demcp_add_test(test_orientation SOURCES ${CMAKE_CURRENT_LIST_DIR}/crystal/test_orientation.cpp LIBS demcp_crystal)
demcp_add_test(test_cubic_fit SOURCES ${CMAKE_CURRENT_LIST_DIR}/crystal/test_cubic_fit.cpp LIBS demcp_crystal)
demcp_add_test(test_direction_stiffness
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/crystal/test_direction_stiffness.cpp LIBS demcp_crystal)
demcp_add_test(test_grains SOURCES ${CMAKE_CURRENT_LIST_DIR}/crystal/test_grains.cpp LIBS demcp_crystal)
