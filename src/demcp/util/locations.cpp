// SPDX-License-Identifier: MIT
#include "demcp/util/locations.hpp"

#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "demcp/util/error.hpp"
#include "demcp/util/process.hpp"

namespace demcp {

namespace fs = std::filesystem;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

}  // namespace

fs::path resource_dir(Resource kind) {
  const bool scripts = kind == Resource::scripts;
  const std::string name = scripts ? "scripts" : "data";
  const char* marker = scripts ? "plot_stress_strain.py" : "cubic_elastic_constants.csv";
  std::vector<fs::path> candidates;
  if (const std::string env = environment(scripts ? "DEMCP_SCRIPTS_DIR" : "DEMCP_DATA_DIR"); !env.empty())
    candidates.emplace_back(env);
  std::error_code ec;
  if (const fs::path exe = fs::read_symlink("/proc/self/exe", ec); !ec)
    candidates.push_back(exe.parent_path() / DEMCP_SHARE_FROM_BIN / name);
  candidates.push_back(fs::path(DEMCP_SOURCE_TREE) / name);
  std::string tried;
  for (const fs::path& dir : candidates) {
    if (fs::is_regular_file(dir / marker, ec)) return fs::weakly_canonical(dir, ec);
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw InputError(std::string(marker) + " not found; set " + (scripts ? "DEMCP_SCRIPTS_DIR" : "DEMCP_DATA_DIR") +
                   " to the folder holding it (tried: " + tried + ")");
}

std::string python_interpreter() {
  const std::string env = environment("DEMCP_PYTHON");
  if (env.empty()) return DEMCP_PYTHON_DEFAULT;
  if (env.find('/') != std::string::npos) return env;
  // A bare name, as a shell would take it: the first executable of that name in PATH.
  std::stringstream path(environment("PATH"));
  for (std::string dir; std::getline(path, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / env).c_str(), X_OK) == 0) return (fs::path(dir) / env).string();
  return env;  // not found: python_plot_problem says that it does not run
}

std::string python_plot_problem(const std::string& python) {
  if (python.empty()) return "no Python interpreter (none found at configure time; set DEMCP_PYTHON)";
  // One interpreter start: exit status 10 plus bit 0 for a missing numpy and bit 1 for matplotlib, so
  // that an interpreter failing in its own way (1, 2, a signal) is not taken for a missing module.
  const int status =
      run_program({python, "-c",
                   "import importlib.util as u, sys\n"
                   "sys.exit(10 + sum(b for b, m in ((1, 'numpy'), (2, 'matplotlib')) if u.find_spec(m) is None))"},
                  true);
  if (status == 10) return "";
  if (status < 11 || status > 13)
    return "the Python interpreter " + python + " does not run (set DEMCP_PYTHON to one with numpy and matplotlib)";
  const int missing = status - 10;
  return "the Python interpreter " + python + " has no " +
         (missing == 1 ? "numpy" : missing == 2 ? "matplotlib" : "numpy and matplotlib") + " (install " +
         (missing == 3 ? "them" : "it") + " there, or set DEMCP_PYTHON to an interpreter that has numpy and matplotlib)";
}

std::string run_plot_script(const std::string& script, const std::vector<std::string>& args, bool quiet) {
  const std::string python = python_interpreter();
  if (std::string problem = python_plot_problem(python); !problem.empty()) return problem;
  fs::path dir;
  try {
    dir = resource_dir(Resource::scripts);
  } catch (const InputError& e) {
    return e.what();
  }
  std::vector<std::string> argv = {python, (dir / script).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const int status = run_program(argv, quiet);
  if (status == 0) return "";
  return python + " " + (dir / script).string() + " " +
         (status < 0 ? std::string("did not exit normally") : "exited with status " + std::to_string(status));
}

}  // namespace demcp
