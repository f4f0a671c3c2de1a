# One library per concern (src/demcp/<concern>), each with its own CMakeLists.txt, so a concern
# names exactly what it depends on; demcp_lib gathers them all for the CLI, tests and benchmarks.
add_library(demcp_deps INTERFACE)
target_include_directories(demcp_deps INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demcp_deps INTERFACE Eigen3::Eigen fmt::fmt)
target_compile_definitions(demcp_deps INTERFACE DEMCP_VERSION="${PROJECT_VERSION}")
if(DEMCP_OPENMP)
  target_link_libraries(demcp_deps INTERFACE OpenMP::OpenMP_CXX)
endif()
if(DEMCP_SANITIZE)
  target_link_options(demcp_deps INTERFACE -fsanitize=${DEMCP_SANITIZE})
endif()

# demcp_add_component(NAME SOURCES a.cpp ... DEPENDS demcp_x ...): a concern's library.
function(demcp_add_component name)
  cmake_parse_arguments(C "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(demcp_${name} STATIC ${C_SOURCES})
  target_link_libraries(demcp_${name} PUBLIC demcp_deps ${C_DEPENDS})
  demcp_target_options(demcp_${name})
  set_property(GLOBAL APPEND PROPERTY DEMCP_COMPONENTS demcp_${name})
endfunction()

foreach(concern core util config crystal analysis manybody io neighbor packing model bonds backend dynamics loading simulation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demcp/${concern}/CMakeLists.txt)
    add_subdirectory(demcp/${concern})
  endif()
endforeach()

get_property(_components GLOBAL PROPERTY DEMCP_COMPONENTS)
add_library(demcp_lib INTERFACE)
target_link_libraries(demcp_lib INTERFACE ${_components})

# The declared graph of the components ("demcp_x: demcp_y;demcp_z" per line), read by the layering
# test (tests/unit/layers/check_layers.cmake) against the folders' #include lines.
set(_graph "")
foreach(_component ${_components})
  get_target_property(_links ${_component} LINK_LIBRARIES)
  list(FILTER _links INCLUDE REGEX "^demcp_")
  list(REMOVE_ITEM _links demcp_deps)
  string(APPEND _graph "${_component}: ${_links}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/demcp_components.txt "${_graph}")
