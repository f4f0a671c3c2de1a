// SPDX-License-Identifier: MIT
// The demcp command line: adds the commands (apps/*_command(s).cpp), parses the arguments, runs the
// chosen command and maps errors to exit codes (0 ok, 1 internal, 2 bad input, 3 numerical failure).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/util/error.hpp"

namespace fs = std::filesystem;
using namespace demcp;

int main(int argc, char** argv) {
  threads::make_idle_threads_passive(argv);
  CLI::App app{"demcp: bonded-particle DEM for the deformation and failure of metals"};
  app.set_version_flag("--version", std::string("demcp ") + DEMCP_VERSION);
  app.require_subcommand(1);
  const std::vector<cli::Command> commands = {cli::add_run_command(app),     cli::add_bench_command(app),
                                              cli::add_elastic_command(app), cli::add_fit_command(app),
                                              cli::add_map_command(app),     cli::add_fields_command(app),
                                              cli::add_texture_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  try {
    for (const cli::Command& c : commands)
      if (*c.app) return c.execute();
  } catch (const InputError& e) {
    std::cerr << "demcp: error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::bad_input);
  } catch (const fs::filesystem_error& e) {
    // A folder or file the user named that cannot be made or read (not a folder, no space, read-only).
    std::cerr << "demcp: error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::bad_input);
  } catch (const NumericalError& e) {
    std::cerr << "demcp: " << e.what() << "\n";
    return static_cast<int>(ExitCode::numerical);
  } catch (const std::exception& e) {
    std::cerr << "demcp: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::internal);
  }
  return 0;
}
