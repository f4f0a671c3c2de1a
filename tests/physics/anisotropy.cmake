demcp_add_test(test_anisotropy SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_anisotropy.cpp LIBS demcp_simulation
  LABEL long COST 83)  # COST: seconds of its longest test on the 2-core VM (Anisotropy.FitAllMaterials)
