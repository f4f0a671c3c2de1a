demcp_add_component(util SOURCES process.cpp output_files.cpp locations.cpp)
# What util/locations.cpp looks up (cmake/install.cmake): the installed share folder relative to
# bin/, the source tree of this build, the interpreter found at configure time.
set_source_files_properties(locations.cpp PROPERTIES COMPILE_DEFINITIONS
  "DEMCP_SHARE_FROM_BIN=\"${DEMCP_SHARE_FROM_BIN}\";DEMCP_SOURCE_TREE=\"${PROJECT_SOURCE_DIR}\";DEMCP_PYTHON_DEFAULT=\"${DEMCP_PYTHON_DEFAULT}\"")
