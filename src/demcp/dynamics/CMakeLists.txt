demcp_add_component(dynamics SOURCES step.cpp DEPENDS demcp_backend demcp_bonds)
