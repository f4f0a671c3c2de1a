demcp_add_component(plasticity SOURCES slip_systems.cpp slip_update.cpp)
