// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_plot.hpp"

#include <cstdlib>
#include <string>
#include <vector>

#include "demcp/simulation/assembly.hpp"
#include "demcp/util/process.hpp"

namespace demcp {

namespace fs = std::filesystem;

namespace {
fs::path scripts_dir() {
  if (const char* env = std::getenv("DEMCP_SCRIPTS_DIR")) return env;
  return fs::path(DEMCP_SCRIPTS_DIR);
}
}  // namespace

void plot_stress_strain(const Config& config, const fs::path& out_dir, bool quiet, std::ostream& log) {
  // Absolute paths, so that no argument is taken for an option of the script.
  const fs::path dir = fs::absolute(out_dir);
  std::vector<std::string> argv = {"/usr/bin/python3", fs::absolute(scripts_dir() / "plot_stress_strain.py").string(),
                                   dir.string(), "-o", (dir / "stress_strain.png").string()};
  const std::string ref = resolve_path(config, "output.reference_curve");
  if (!ref.empty()) argv.insert(argv.end(), {"--reference", fs::absolute(ref).string()});
  if (run_program(argv, true) != 0 && !quiet)
    log << "  note: stress_strain.png not written (needs /usr/bin/python3 with matplotlib)\n";
}

}  // namespace demcp
