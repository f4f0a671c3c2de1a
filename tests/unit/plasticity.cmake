demcp_add_test(test_slip_systems
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plasticity/test_slip_systems.cpp LIBS demcp_plasticity)
demcp_add_test(test_slip_update
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plasticity/test_slip_update.cpp LIBS demcp_plasticity)
demcp_add_test(test_slip_stage
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/plasticity/test_slip_stage.cpp LIBS demcp_dynamics demcp_packing)
