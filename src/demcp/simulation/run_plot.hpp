// SPDX-License-Identifier: MIT
// stress_strain.png: the plotting script run on a finished run's folder.
#pragma once
#include <filesystem>
#include <ostream>

#include "demcp/config/config.hpp"

namespace demcp {

// Draws out_dir/stress_strain.png (with output.reference_curve when set) by running
// scripts/plot_stress_strain.py. A missing interpreter or matplotlib is no error: the run's results
// stand without the picture, and unless `quiet` a note on `log` says so.
void plot_stress_strain(const Config& config, const std::filesystem::path& out_dir, bool quiet, std::ostream& log);

}  // namespace demcp
