demcp_add_test(test_local_strain SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_local_strain.cpp
  LIBS demcp_analysis)
demcp_add_test(test_curve_metrics SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_curve_metrics.cpp
  LIBS demcp_analysis)
demcp_add_test(test_integrity SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_integrity.cpp
  LIBS demcp_analysis)
demcp_add_test(test_localisation SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_localisation.cpp
  LIBS demcp_analysis)
demcp_add_test(test_curve_metrics_run SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_curve_metrics_run.cpp
  LIBS demcp_simulation)
demcp_add_test(test_unloading_modulus SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_unloading_modulus.cpp
  LIBS demcp_analysis)
# Pole figures, inverse pole figures and fibre fractions of cubic crystals (demcp texture).
demcp_add_test(test_texture SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_texture.cpp
  LIBS demcp_analysis demcp_crystal)
demcp_add_test(test_nelder_mead SOURCES ${CMAKE_CURRENT_LIST_DIR}/analysis/test_nelder_mead.cpp LIBS demcp_deps)
