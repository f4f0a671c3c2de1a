demcp_add_test(test_run_checks SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_run_checks.cpp LIBS demcp_simulation)
demcp_add_test(test_grain_assembly SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_grain_assembly.cpp LIBS demcp_simulation)
demcp_add_test(test_resources SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_resources.cpp LIBS demcp_simulation)
demcp_add_test(test_probe_nonlinearity SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_probe_nonlinearity.cpp LIBS demcp_simulation)
# Unload-reload's grip turn and schedule, and the lateral strain's gauge (loading/tensile.hpp, simulation/unloading.hpp).
demcp_add_test(test_unload_reload SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_unload_reload.cpp LIBS demcp_simulation)
# A tensile run stepped from outside in chunks writes the bits of the run in one go (simulation/tensile_simulation.hpp).
demcp_add_test(test_tensile_simulation SOURCES ${CMAKE_CURRENT_LIST_DIR}/simulation/test_tensile_simulation.cpp LIBS demcp_simulation)
