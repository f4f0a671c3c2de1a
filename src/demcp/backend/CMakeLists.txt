demcp_add_component(backend SOURCES cpu.cpp DEPENDS demcp_bonds)
