demcp_add_component(crystal SOURCES
  orientation.cpp
  cubic_fit.cpp
  fibonacci_sphere.cpp
  affine_stiffness.cpp
  direction_stiffness.cpp
  grains.cpp
  neper_tess.cpp
  orientation_file.cpp
  DEPENDS demcp_util
)
