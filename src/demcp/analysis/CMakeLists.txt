demcp_add_component(analysis SOURCES local_strain.cpp curve_metrics.cpp integrity.cpp disjoint_sets.cpp texture.cpp
  localisation.cpp unloading_modulus.cpp)
