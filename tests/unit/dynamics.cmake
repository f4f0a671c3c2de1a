demcp_add_test(test_integrator SOURCES ${CMAKE_CURRENT_LIST_DIR}/dynamics/test_integrator.cpp LIBS demcp_dynamics demcp_packing)
demcp_add_test(test_timestep SOURCES ${CMAKE_CURRENT_LIST_DIR}/dynamics/test_timestep.cpp LIBS demcp_dynamics demcp_packing)
