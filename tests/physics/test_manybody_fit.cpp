// SPDX-License-Identifier: MIT
// `demcp fit --model manybody` (docs/derivations.md §2.3) on the default random packing: every metal of the
// reference table within 2 % on C11, C12 and C44 and stable; a random Cu polycrystal of 100 grains
// with the parameters the fit found for Cu (examples/copper/cu_polycrystal.yaml) inside the
// Hashin–Shtrikman bounds (docs/derivations.md §3, §8 T11); an undamped run of the
// fitted crystal conserving energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "demcp/backend/backend.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"

using namespace demcp;

namespace {

// Ctest sets DEMCP_SOURCE_DIR; run by hand, the source tree this test was built from.
std::string source_dir() {
  const char* source = std::getenv("DEMCP_SOURCE_DIR");
  return source != nullptr ? source : DEMCP_SOURCE_DIR_DEFAULT;
}

std::vector<std::string> as_overrides(const std::vector<std::pair<std::string, std::string>>& settings) {
  std::vector<std::string> out;
  for (const auto& [key, value] : settings) out.push_back(key + "=" + value);
  return out;
}

const FitResult& copper_fit() {
  static const FitResult fit = fit_manybody_model(material_constants("cu"), default_config({}));
  return fit;
}

double total_energy(const System& s) {
  return backend::kinetic_energy(s) + backend::bond_energy(s) + backend::manybody_energy(s);
}

// Fits each metal of `ids` (all metals of the table when empty) and checks each within 2 % and stable.
void expect_metals_fitted(const std::vector<std::string>& ids) {
  const ManyBodyFitCell cell = manybody_fit_cell(default_config({}));
  std::printf("%-18s %7s %7s %7s | %7s %7s %7s | %6s %6s %6s | %s\n", "id", "C11", "C12", "C44", "C11_fit", "C12_fit",
              "C44_fit", "err11%", "err12%", "err44%", "lambda_min/lambda_max");
  int fitted = 0;
  for (const MaterialEntry& m : material_table()) {
    if (!is_metal(m) || (!ids.empty() && std::find(ids.begin(), ids.end(), m.id) == ids.end())) continue;
    ++fitted;
    const FitResult r = fit_manybody_model(m.constants, cell);
    ASSERT_TRUE(r.stability.has_value());
    std::printf("%-18s %7.1f %7.1f %7.1f | %7.1f %7.1f %7.1f | %+6.2f %+6.2f %+6.2f | %.2e\n", m.id.c_str(),
                m.constants.C11 * 1e-9, m.constants.C12 * 1e-9, m.constants.C44 * 1e-9, r.achieved.C11 * 1e-9,
                r.achieved.C12 * 1e-9, r.achieved.C44 * 1e-9, 100 * r.rel_error[0], 100 * r.rel_error[1],
                100 * r.rel_error[2], r.stability->lambda_min / r.stability->lambda_max);
    std::fflush(stdout);
    EXPECT_TRUE(r.reachable) << m.id << ": " << r.reason;
    for (double e : r.rel_error) EXPECT_LE(std::abs(e), 0.02) << m.id;
    EXPECT_TRUE(r.stability->stable) << m.id;
  }
  EXPECT_EQ(fitted, ids.empty() ? fitted : static_cast<int>(ids.size()));
}

}  // namespace

// Every metal of the reference table (28: fcc, bcc, B2 and alloys; Zener ratio 0.7 to 8.4, Cauchy
// ratio C12/C44 up to 4.7), each fitted to 2 % and stable: about 3 minutes on 2 cores with the static probe.
TEST(ManyBodyFit, EveryMetalOfTheTableWithinTwoPercent) { expect_metals_fitted({}); }

// A random Cu polycrystal (docs/derivations.md §3, §8 T11: K 137.07 GPa, G_HS in [45.96, 49.45] GPa) with the
// parameters of examples/copper/cu_polycrystal.yaml, which `demcp fit --model manybody --material cu`
// found on an 8 000-element single-crystal cell. First the single crystal of those parameters on that
// cell is Cu (each constant within the fit's 2 %), then 100 grains on a 27 000-element cell (270
// elements per grain) give K within 2 % and G inside the bounds. Grains of 80 elements (the 8 000 cell)
// relax too little: G 50.06 GPa, 1.2 % above G_HS+; 12 elements per grain give 51.5 GPa.
TEST(ManyBodyFit, CopperPolycrystalInsideHashinShtrikmanBounds) {
  const std::string example = source_dir() + "/examples/copper/cu_polycrystal.yaml";
  const CubicTarget cu = material_constants("cu");
  const ElasticReport crystal = elastic_report(load_config(example, {"grains.count=1", "elastic.cell_elements=8000"}));
  EXPECT_NEAR(crystal.crystal.C11 / cu.C11, 1.0, 0.02);
  EXPECT_NEAR(crystal.crystal.C12 / cu.C12, 1.0, 0.02);
  EXPECT_NEAR(crystal.crystal.C44 / cu.C44, 1.0, 0.02);
  const ElasticReport r = elastic_report(load_config(example, {}));
  const CubicBounds bounds = cubic_polycrystal_bounds(cu.C11, cu.C12, cu.C44);
  std::printf("Cu polycrystal: %zu elements, K %.2f GPa, G %.2f GPa (HS %.2f-%.2f), %d CG iterations\n", r.elements,
              r.iso.K * 1e-9, r.iso.G * 1e-9, bounds.G_hs_lower * 1e-9, bounds.G_hs_upper * 1e-9, r.relax_iterations);
  ASSERT_TRUE(r.relaxed);
  EXPECT_GE(r.elements, 100u * 250u);
  EXPECT_NEAR(r.iso.K / bounds.K, 1.0, 0.02);
  EXPECT_GE(r.iso.G, bounds.G_hs_lower);
  EXPECT_LE(r.iso.G, bounds.G_hs_upper);
}

TEST(ManyBodyFit, FittedCopperUndampedRunConservesEnergy) {
  const FitResult& fit = copper_fit();
  ASSERT_TRUE(fit.reachable) << fit.reason;
  const Config c = fit_cell_config(default_config(as_overrides(fit.settings)));
  System s = build_assembly(c).system;
  s.model.damping.local = s.model.damping.viscous = 0.0;
  s.model.bond.rules.break_in_tension = s.model.bond.rules.break_in_shear = false;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  double v_scale = 1e-3;  // m/s: strains of order 1e-6, far below any bond strength
  for (Vec3& v : s.elements.v) v = v_scale * Vec3(gauss(rng), gauss(rng), gauss(rng));
  // Velocity Verlet's energy error is second order in dt and bounded: halving dt divides it by 4.
  const auto drift = [&](double dt, int steps) {
    System run = s;
    run.dt = dt;
    evaluate_forces(run, false);
    const double e0 = total_energy(run);
    double worst = 0;
    for (int n = 0; n < steps; ++n) {
      step(run, false);
      worst = std::max(worst, std::abs(total_energy(run) - e0));
    }
    return std::pair{worst, e0};
  };
  const double dt = s.dt;
  const auto [coarse, e0] = drift(dt, 2000);
  const auto [fine, e0_fine] = drift(0.5 * dt, 4000);
  std::printf("fitted Cu, undamped: |dE|/E0 %.3g at dt, %.3g at dt/2\n", coarse / e0, fine / e0_fine);
  EXPECT_LT(coarse, 0.01 * e0);
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_LT(coarse / fine, 5.0);
}
