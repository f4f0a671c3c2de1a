// SPDX-License-Identifier: MIT
// The many-body term under plastic flow (docs/model.md §4, §5). A bond that re-forms takes its current
// branch as the term's reference, so re-formation relaxes the term as it relaxes the pair bond: without
// hardening the flow curve stays flat, as it does with the pair bonds alone. Were the term's reference
// the assembly geometry, every slip would load it elastically: the stress then rose by 28 % between
// 1.5 and 2.8 % strain (tangent 25 GPa) on this very run. Not quasi-static (unbalanced-force ratio up
// to 0.3): 180 elements at 0.5 m/s; a quarter of that rate gives the same flatness (−3.5 %).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "demcp/simulation/tensile_run.hpp"
#include "../support/cli.hpp"
#include "../support/curve.hpp"

using namespace demcp;
namespace fs = std::filesystem;

namespace {

using test::source_dir;

using test::Curve;
using test::mean_stress;
using test::read_curve;

}  // namespace

TEST(ManyBodyPlasticity, CopperTermWithReformationAndNoHardeningFlowsFlat) {
  // The paper's small cylinder (examples/paper/hardening_exponential_cylinder.yaml: shear-only failure,
  // re-formation) shrunk to about 180 elements, without hardening, with copper's pair modulus and
  // many-body ΔC (examples/copper/cu_polycrystal.yaml) and a shear strength low enough to flow from
  // 0.5 % strain.
  const fs::path src = source_dir();
  const Config cu = load_config((src / "examples" / "copper" / "cu_polycrystal.yaml").string(), {});
  std::vector<std::string> overrides = {
      "hardening.scheme=none",        "specimen.gauge_diameter=1.9e-3", "specimen.gauge_length=3.8e-3",
      "bonds.shear_strength=0.075e9", "loading.velocity=0.5",           "loading.max_strain=0.03",
      "output.vtk=false",             "output.plot=false",              "manybody.type=local_strain"};
  for (const char* key : {"bonds.modulus", "manybody.dC11", "manybody.dC12", "manybody.dC44"})
    overrides.push_back(fmt::format("{}={:.17g}", key, cu.get_real(key)));
  const Config config =
      load_config((src / "examples" / "paper" / "hardening_exponential_cylinder.yaml").string(), overrides);
  RunOptions options;
  options.out_dir = fs::temp_directory_path() / ("demcp_manybody_plasticity_" + std::to_string(getpid()));
  options.quiet = true;
  fs::remove_all(options.out_dir);
  run_tensile_test(config, options);
  const Curve c = read_curve(options.out_dir);
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(options.out_dir / "summary.json"));
  fs::remove_all(options.out_dir);
  // Plastic flow: more re-formations than bonds (measured: 2 846 of 540 bonds).
  EXPECT_GT(summary.at("bonds_reformed").get<double>(), summary.at("n_bonds").get<double>());
  // Flat: the mean stress near 1.5 % and near 2.8 % strain (windows of 0.4 %, about 25 records each)
  // differ by less than 5 % of the mean over 1.5-2.8 %. Measured: 228 and 220 MPa, −3.4 % (seed 2:
  // −2.8 %); with the assembly geometry as the reference 710 and 938 MPa, +28 %.
  const double early = mean_stress(c, 0.015, 0.019), late = mean_stress(c, 0.024, 0.028);
  const double mean = mean_stress(c, 0.015, 0.028);
  std::cout << "flow stress " << early * 1e-6 << " MPa at 1.5-1.9 %, " << late * 1e-6 << " MPa at 2.4-2.8 %\n";
  EXPECT_LT(std::abs(late - early), 0.05 * mean);
}
