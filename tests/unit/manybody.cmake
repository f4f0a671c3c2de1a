demcp_add_test(test_local_strain_energy
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/manybody/test_local_strain_energy.cpp LIBS demcp_manybody)
