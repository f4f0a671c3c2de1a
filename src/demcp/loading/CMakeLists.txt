demcp_add_component(loading SOURCES tensile.cpp elastic_probe.cpp linear_response.cpp stability.cpp DEPENDS demcp_dynamics demcp_packing)
