demcp_add_test(test_manybody_pipeline SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manybody_pipeline.cpp LIBS demcp_loading
  LABEL physics)
demcp_add_test(test_manybody_fit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manybody_fit.cpp LIBS demcp_simulation
  LABEL long COST 225)  # ManyBodyFit.CopperPolycrystalInsideHashinShtrikmanBounds
# The Cu polycrystal test reads examples/ through DEMCP_SOURCE_DIR (set by ctest) or, run by hand, this
# default. Long tests are not built with -DDEMCP_LONG_TESTS=OFF (the sanitizer builds).
if(TARGET test_manybody_fit)
  target_compile_definitions(test_manybody_fit PRIVATE DEMCP_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
endif()
demcp_add_test(test_manybody_plasticity SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_manybody_plasticity.cpp
  LIBS demcp_simulation LABEL physics)
