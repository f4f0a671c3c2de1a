demcp_add_test(test_lattice_elastic SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_lattice_elastic.cpp LIBS demcp_simulation
  LABEL physics)
demcp_add_test(test_dogbone_modulus SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_dogbone_modulus.cpp LIBS demcp_simulation
  LABEL long COST 52)  # COST: seconds of its longest test on the 2-core VM (ctest's cost data, 2026-12-18)
demcp_add_test(test_paper_results SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_paper_results.cpp LIBS demcp_simulation
  LABEL long COST 510)  # Nimonic75.CalibratedModelStretchesPastThirtyPercentAndPeaksInTheReferenceBand
