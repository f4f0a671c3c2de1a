demcp_add_component(simulation SOURCES assembly.cpp calibration.cpp manybody_fit.cpp fields.cpp frame_fields.cpp frame_texture.cpp frames.cpp tensile_run.cpp resources.cpp run_checks.cpp run_limits.cpp run_resume.cpp bench.cpp
  stress_strain_record.cpp run_state.cpp unloading.cpp tensile_driver.cpp run_summary.cpp run_log.cpp run_plot.cpp
  DEPENDS demcp_util demcp_loading demcp_config demcp_crystal demcp_io demcp_analysis)
# The calibration by concern (calibration.cpp: the reference materials).
target_sources(demcp_simulation PRIVATE elastic_report.cpp pair_family.cpp pair_fit.cpp domain_map.cpp)
