# The Python module `demcp`: a package folder python/demcp (pure Python) around the compiled
# extension demcp._core (pybind11). In the build tree the package is assembled in
# ${CMAKE_BINARY_DIR}/python, so `PYTHONPATH=<build>/python` imports it; `cmake --install` puts it in
# DEMCP_PYTHON_INSTALL_DIR under the prefix.
# For the interpreter the plots use (cmake/install.cmake: /usr/bin/python3 first, which sees Debian's
# numpy); pybind11 builds for the Python3 found here.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(demcp_python MODULE NO_EXTRAS bindings/module.cpp bindings/config.cpp bindings/tools.cpp bindings/simulation.cpp)
target_link_libraries(demcp_python PRIVATE demcp_lib)
demcp_target_options(demcp_python)
set(package_dir ${CMAKE_BINARY_DIR}/python/demcp)
set_target_properties(demcp_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demcp/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# Debian's interpreter searches <prefix>/lib/python3/dist-packages for /usr and
# <prefix>/lib/python3.X/dist-packages for /usr/local; other prefixes need PYTHONPATH (docs/python.md).
set(DEMCP_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS demcp_python LIBRARY DESTINATION ${DEMCP_PYTHON_INSTALL_DIR}/demcp)
install(FILES ${package_sources} DESTINATION ${DEMCP_PYTHON_INSTALL_DIR}/demcp)
