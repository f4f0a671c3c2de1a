demcp_add_component(backend SOURCES cpu.cpp manybody_stage.cpp contact_stage.cpp slip_stage.cpp threads.cpp DEPENDS demcp_bonds demcp_manybody demcp_plasticity)
