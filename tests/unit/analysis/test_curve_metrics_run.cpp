// SPDX-License-Identifier: MIT
// Young's modulus of a whole tensile run (summary.json youngs_modulus_Pa): fitted on the records after
// the start-up ramp only (analysis/curve_metrics.hpp), so a run that ends inside its ramp reports none.
// A 214-element cylinder of the default material with bond failure off: a run takes well under a second.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include <unistd.h>

#include "demcp/config/config.hpp"
#include "demcp/simulation/tensile_run.hpp"

using namespace demcp;
namespace fs = std::filesystem;

namespace {

nlohmann::json run_cylinder(const std::string& max_strain) {
  const Config c = default_config({"specimen.shape=cylinder", "specimen.gauge_diameter=2.0e-3",
                                   "specimen.gauge_length=4.0e-3", "bonds.break_in_tension=false",
                                   "bonds.break_in_shear=false", "output.record_every=5", "output.vtk=false",
                                   "output.plot=false", "loading.max_strain=" + max_strain});
  RunOptions o;
  o.out_dir = fs::temp_directory_path() / ("demcp_curve_run_" + std::to_string(getpid())) / max_strain;
  o.quiet = true;
  o.threads = 1;
  fs::remove_all(o.out_dir);
  run_tensile_test(c, o);
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(o.out_dir / "summary.json"));
  fs::remove_all(o.out_dir.parent_path());
  return j;
}

}  // namespace

// The ramp lasts three wave transits, 2.5 µs here, about 0.3 % grip strain: a run to 0.1 % ends in it
// (it reported 1 664 GPa, fitted on the accelerating specimen's inertia), one to 2 % goes on past it.
TEST(CurveMetricsRun, ModulusOnlyAfterTheRamp) {
  const nlohmann::json in_ramp = run_cylinder("0.001");
  EXPECT_TRUE(in_ramp.at("youngs_modulus_Pa").is_null()) << in_ramp.at("youngs_modulus_Pa");
  EXPECT_TRUE(in_ramp.at("yield_stress_0p2_Pa").is_null());
  const nlohmann::json past = run_cylinder("0.02");
  ASSERT_TRUE(past.at("youngs_modulus_Pa").is_number()) << past.dump();
  EXPECT_GT(past.at("youngs_modulus_Pa").get<double>(), 0.0);
}
