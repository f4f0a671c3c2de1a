// SPDX-License-Identifier: MIT
// demcp fields: D2min and cage strain between two frames of a run, and where the strain localises.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <utility>

#include "commands.hpp"
#include "demcp/simulation/frame_fields.hpp"

namespace demcp::cli {

namespace fs = std::filesystem;

namespace {

struct FieldsArgs {
  CommonArgs common;
  std::string ref, cur, out;
  bool force = false;
};

void print_fields(const FrameFieldsSummary& r, const fs::path& out) {
  const Mat3& F = r.F_macro;
  std::cout << r.elements << " elements, " << r.cage_bonds << " cage bonds (intact in REF), " << r.cage_bonds_broken
            << " of them broken in CUR, " << r.without_cage << " elements with < 3 cage neighbours\n"
            << "macroscopic F: [" << F(0, 0) << " " << F(0, 1) << " " << F(0, 2) << "; " << F(1, 0) << " " << F(1, 1)
            << " " << F(1, 2) << "; " << F(2, 0) << " " << F(2, 1) << " " << F(2, 2) << "]\n"
            << "d2min mean " << r.d2min_mean << " m^2, max " << r.d2min_max << " m^2; shear_strain mean "
            << r.shear_strain_mean << ", max " << r.shear_strain_max << "; " << out.string() << "\n";
  for (const auto& [name, l] :
       {std::pair{"shear_strain", r.shear_localisation}, std::pair{"volumetric_strain", r.volumetric_localisation}}) {
    const Vec3 w = l.extents.sigma * 1e3;
    std::cout << fmt::format(
        "largest {:g} % of {}: {} elements in {} clusters over the cage bonds (mean size {:.3g}; as many at random: "
        "{:.3g}), the largest {} elements, principal extents {:.3g} {:.3g} {:.3g} mm (standard deviations; a "
        "band is thin along the first), its normal {:.0f} deg from z\n",
        100 * localisation_fraction, name, l.marked, l.clusters, l.mean_size(), l.control_mean_size(), l.largest, w[0],
        w[1], w[2], std::acos(std::min(1.0, std::abs(l.extents.axes(2, 0)))) * 180 / M_PI);
  }
}

int fields(const FieldsArgs& f) {
  const fs::path cur = f.cur;
  const fs::path out = f.out.empty() ? cur.parent_path() / (cur.stem().string() + "_fields.vtu") : fs::path(f.out);
  check_result_file(out, {f.ref, f.cur}, f.force, "fields: output");
  use_threads(f.common);
  print_fields(write_fields_between_frames(f.ref, f.cur, out), out);
  return 0;
}

}  // namespace

Command add_fields_command(CLI::App& app) {
  auto f = std::make_shared<FieldsArgs>();
  auto* cmd =
      app.add_subcommand("fields", "D2min and cage strain between two saved frames (REF's intact bonds as cages)");
  cmd->add_option("ref", f->ref, "Reference frame (.vtu written by demcp run)")->required();
  cmd->add_option("cur", f->cur, "Current frame (.vtu of the same run)")->required();
  // An output file, not a folder: the one VTU this command writes.
  cmd->add_option("--out", f->out, "VTU to write (default: beside CUR, <CUR>_fields.vtu)");
  add_common_options(cmd, f->common, 0, "");
  cmd->add_flag("--force", f->force, "Replace an earlier output VTU (never REF or CUR)");
  return {cmd, [f] { return fields(*f); }};
}

}  // namespace demcp::cli
