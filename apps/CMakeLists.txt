# The command line: main.cpp parses and dispatches, one file per group of commands, cli.cpp what
# they share (the common flags, output files, the progress line).
add_executable(demcp main.cpp cli.cpp run_commands.cpp calibration_commands.cpp fields_command.cpp texture_command.cpp)
target_link_libraries(demcp PRIVATE demcp_lib CLI11::CLI11)
demcp_target_options(demcp)
install(TARGETS demcp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
