// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_plot.hpp"

#include <string>
#include <vector>

#include "demcp/simulation/assembly.hpp"
#include "demcp/util/locations.hpp"

namespace demcp {

namespace fs = std::filesystem;

void plot_stress_strain(const Config& config, const fs::path& out_dir, bool quiet, std::ostream& log) {
  // Absolute paths, so that no argument is taken for an option of the script.
  const fs::path dir = fs::absolute(out_dir);
  std::vector<std::string> args = {dir.string(), "-o", (dir / "stress_strain.png").string()};
  const std::string ref = resolve_path(config, "output.reference_curve");
  if (!ref.empty()) args.insert(args.end(), {"--reference", fs::absolute(ref).string()});
  if (const std::string why = run_plot_script("plot_stress_strain.py", args, true); !why.empty() && !quiet)
    log << "  note: stress_strain.png not written: " << why << "\n";
}

}  // namespace demcp
