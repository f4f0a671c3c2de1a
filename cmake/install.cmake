# Where demcp finds its files and its Python interpreter, and what `cmake --install` puts where.
include(GNUInstallDirs)

# The interpreter for the plotting scripts, found once here and compiled in as the default
# (DEMCP_PYTHON overrides it at run time). /usr/bin/python3 first: Debian's numpy and matplotlib
# (python3-numpy, python3-matplotlib) are installed for it, not for another python3 that may come
# first in PATH. -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
set(DEMCP_PYTHON_DEFAULT "")
if(Python3_Interpreter_FOUND)
  set(DEMCP_PYTHON_DEFAULT "${Python3_EXECUTABLE}")
  foreach(module numpy matplotlib)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${module}" RESULT_VARIABLE _missing OUTPUT_QUIET ERROR_QUIET)
    if(_missing)
      message(WARNING "${Python3_EXECUTABLE} has no ${module}: demcp will not draw its plots "
                      "(install python3-${module}, or give -DPython3_EXECUTABLE= an interpreter that has it)")
    endif()
  endforeach()
else()
  message(WARNING "No Python 3 interpreter found: demcp will not draw its plots (set DEMCP_PYTHON at run time)")
endif()

# The installed layout: bin/demcp, share/demcp/{scripts,data,examples}. The binary looks for its
# share folder relative to its own location, so the prefix can move after installation (bin/demcp
# itself: apps/CMakeLists.txt).
file(RELATIVE_PATH DEMCP_SHARE_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/demcp")
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/demcp/scripts FILES_MATCHING PATTERN "*.py")
install(DIRECTORY data examples DESTINATION ${CMAKE_INSTALL_DATADIR}/demcp)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/demcp)
