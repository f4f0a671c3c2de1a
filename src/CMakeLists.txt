# One library, one folder per concern. Each folder lists its own sources in sources.cmake,
# so a change to one concern never edits another's build file.
set(DEMCP_SOURCES)
foreach(concern core util config packing crystal bonds manybody neighbor dynamics loading analysis io backend)
  include(${CMAKE_CURRENT_SOURCE_DIR}/demcp/${concern}/sources.cmake OPTIONAL)
endforeach()
list(TRANSFORM DEMCP_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

add_library(demcp_lib STATIC ${DEMCP_SOURCES})
set_target_properties(demcp_lib PROPERTIES OUTPUT_NAME demcp)
target_include_directories(demcp_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demcp_lib PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
if(DEMCP_OPENMP)
  target_link_libraries(demcp_lib PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(demcp_lib PUBLIC DEMCP_VERSION="${PROJECT_VERSION}"
  DEMCP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
demcp_target_options(demcp_lib)
if(DEMCP_SANITIZE)
  target_link_options(demcp_lib INTERFACE -fsanitize=${DEMCP_SANITIZE})
endif()
