demcp_add_component(packing SOURCES packing.cpp specimen.cpp DEPENDS demcp_neighbor demcp_util)
