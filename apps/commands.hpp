// SPDX-License-Identifier: MIT
// The commands of the demcp command line, one function each that adds its subcommand and options to
// the application and returns what runs it.
#pragma once
#include "cli.hpp"

namespace demcp::cli {

Command add_run_command(CLI::App& app);      // run_commands.cpp
Command add_bench_command(CLI::App& app);    // run_commands.cpp
Command add_elastic_command(CLI::App& app);  // calibration_commands.cpp
Command add_fit_command(CLI::App& app);      // calibration_commands.cpp
Command add_map_command(CLI::App& app);      // calibration_commands.cpp
Command add_fields_command(CLI::App& app);   // fields_command.cpp
Command add_texture_command(CLI::App& app);  // texture_command.cpp

}  // namespace demcp::cli
