// SPDX-License-Identifier: MIT
// The lateral strain and unload-reload of a tensile run against elasticity, on an isotropic random
// packing of the default pair bonds pulled slowly (0.05 m/s) to 0.1 % strain, where no bond breaks:
// - at step 0 the specimen is its reference configuration, so its lateral strain is exactly 0;
// - in the elastic range -lateral/axial strain is the Poisson ratio nu = (3K - 2G) / (2 (3K + G)) that
//   `demcp elastic` measures on a periodic cell of the same material. Both are single random packings:
//   the cell's nu varies by 0.0007 (standard deviation over seeds 1-8, 0.1469-0.1486), the 4 mm
//   cylinder's by 0.006 (seeds 1-8, 0.140-0.156; mean 0.149 against the cells' 0.148), so the bound
//   is three of the cylinder's standard deviations, 0.018;
// - an unloading in the elastic range retraces the loading line: its modulus is the loading's
//   Young's modulus within 3 %. (Measured 1.1 % here; 2.6 % at 0.1 m/s and 7 % at 0.2 m/s, the gap
//   being the inertia and local damping of a run that is not quite quasi-static.)
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/run_files.hpp"
#include "../support/cli.hpp"

namespace fs = std::filesystem;
using demcp::test::file_text;
using demcp::test::json_file;
using demcp::test::run_demcp;

namespace {

// The CSV's columns by name.
std::map<std::string, std::vector<double>> csv_columns(const fs::path& path) {
  std::istringstream in(file_text(path));
  std::string line, name;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream header(line); std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string value;
    for (std::size_t k = 0; k < names.size() && std::getline(row, value, ','); ++k)
      columns[names[k]].push_back(std::stod(value));
  }
  return columns;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= static_cast<double>(x.size());
  my /= static_cast<double>(x.size());
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  return sxy / sxx;
}

}  // namespace

TEST(TensileLateral, PoissonRatioOfTheGaugeSurfaceAndAnElasticUnloading) {
  const fs::path d = demcp::test::scratch_dir("tensile_lateral");
  const auto cell = run_demcp("elastic --out " + (d / "cell").string());
  ASSERT_EQ(cell.code, 0) << cell.output;
  const nlohmann::json c = json_file(d / "cell" / "stiffness.json");
  const double K = c["K_Pa"], G = c["G_Pa"];
  const double nu_cell = (3 * K - 2 * G) / (2 * (3 * K + G));

  const auto run = run_demcp(
      "run --quiet --threads 1 --set specimen.shape=cylinder --set specimen.gauge_diameter=4e-3"
      " --set specimen.gauge_length=6e-3 --set loading.velocity=0.05 --set loading.max_strain=0.001"
      " --set loading.unload_at=[0.0005] --set output.record_every=20 --set output.vtk=false"
      " --set output.plot=false --out " + (d / "run").string());
  ASSERT_EQ(run.code, 0) << run.output;
  const nlohmann::json s = json_file(d / "run" / "summary.json");
  ASSERT_EQ(s["bonds_broken_tension"], 0);
  ASSERT_EQ(s["bonds_broken_shear"], 0);
  auto col = csv_columns(d / "run" / "stress_strain.csv");
  const std::vector<double>& strain = col["strain"];
  const std::vector<double>& lateral = col["lateral_strain"];
  ASSERT_FALSE(lateral.empty());
  EXPECT_EQ(lateral[0], 0.0);

  // The loading line past the start-up ramp, up to the turn.
  std::vector<double> axial, radial;
  for (std::size_t k = 0; k < strain.size() && strain[k] < 0.0005; ++k)
    if (strain[k] >= 0.0002) {
      axial.push_back(strain[k]);
      radial.push_back(lateral[k]);
    }
  ASSERT_GE(axial.size(), 10u);
  const double nu_run = -slope(axial, radial);
  EXPECT_NEAR(nu_run, nu_cell, 0.018) << "cell " << nu_cell;

  const double E = s["youngs_modulus_Pa"];
  ASSERT_EQ(s["unloading_moduli_Pa"].size(), 1u);
  const double unloading = s["unloading_moduli_Pa"][0];
  EXPECT_NEAR(unloading / E, 1.0, 0.03) << "E " << E << " Pa, unloading " << unloading << " Pa";
}
