demcp_add_test(test_local_strain_energy
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/manybody/test_local_strain_energy.cpp LIBS demcp_manybody)
demcp_add_test(test_manybody_reference
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/manybody/test_manybody_reference.cpp LIBS demcp_dynamics demcp_packing)
