demcp_add_test(test_parallel_bond SOURCES ${CMAKE_CURRENT_LIST_DIR}/bonds/test_parallel_bond.cpp LIBS demcp_bonds)
demcp_add_test(test_bond_events SOURCES ${CMAKE_CURRENT_LIST_DIR}/bonds/test_bond_events.cpp
  LIBS demcp_dynamics demcp_packing)
demcp_add_test(test_contact SOURCES ${CMAKE_CURRENT_LIST_DIR}/bonds/test_contact.cpp LIBS demcp_dynamics)
demcp_add_test(test_rewiring SOURCES ${CMAKE_CURRENT_LIST_DIR}/bonds/test_rewiring.cpp LIBS demcp_dynamics)
