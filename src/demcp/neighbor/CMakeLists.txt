demcp_add_component(neighbor SOURCES pair_search.cpp)
