// SPDX-License-Identifier: MIT
// Where the program finds its own files (the plotting scripts, the material data) and the Python
// interpreter that runs the scripts: one lookup for all of them, so that an installed binary, a
// binary in any build folder and the tests agree.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace demcp {

enum class Resource { scripts, data };

// The folder of `kind`, the first of these that holds its marker file (plot_stress_strain.py for the
// scripts, cubic_elastic_constants.csv for the data):
//   1. $DEMCP_SCRIPTS_DIR or $DEMCP_DATA_DIR, when set (a user's own copy);
//   2. <folder of the executable>/../share/demcp/<kind>: the layout `cmake --install` writes;
//   3. <source tree>/<kind>, the source tree the binary was configured from: a build folder anywhere.
// InputError naming the marker and every folder tried when none holds it.
std::filesystem::path resource_dir(Resource kind);

// The interpreter for the scripts: $DEMCP_PYTHON when set (an absolute path, or a name looked up in
// PATH), else the one CMake found at configure time (DEMCP_PYTHON_DEFAULT). Empty when there is none.
std::string python_interpreter();

// Why `python` cannot draw the plots, or "" when it can: it does not run, or it lacks numpy or
// matplotlib. The message names the interpreter and the missing modules.
std::string python_plot_problem(const std::string& python);

// Runs scripts/<script> with `args` (verbatim, no shell) under python_interpreter(), its output sent
// to /dev/null when `quiet`. Returns "" on success, else why it did not run or what it returned, for
// a note such as "stress_strain.png not written: <reason>".
std::string run_plot_script(const std::string& script, const std::vector<std::string>& args, bool quiet);

}  // namespace demcp
