demcp_add_component(simulation SOURCES assembly.cpp
  DEPENDS demcp_loading demcp_config demcp_crystal demcp_io demcp_analysis)
