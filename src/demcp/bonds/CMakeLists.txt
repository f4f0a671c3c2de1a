demcp_add_component(bonds SOURCES network.cpp events.cpp rewiring.cpp manybody_reference.cpp
  DEPENDS demcp_model demcp_neighbor demcp_crystal demcp_manybody)
