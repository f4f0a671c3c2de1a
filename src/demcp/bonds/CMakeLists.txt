demcp_add_component(bonds SOURCES network.cpp events.cpp rewiring.cpp DEPENDS demcp_neighbor demcp_crystal)
