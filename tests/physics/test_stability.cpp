// SPDX-License-Identifier: MIT
// The stability check (loading/stability.hpp) against the phonon spectra of docs/derivations.md §8 on the
// wave vectors a periodic 4×4×4 FCC cell holds, q = 2π/(4a)·(h, k, l): the values below are the extremes
// of the translational and the 6-dof dynamical matrices over that grid, computed independently.
#include <gtest/gtest.h>

#include <random>

#include "../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/loading/linear_response.hpp"
#include "demcp/loading/stability.hpp"

using namespace demcp;

namespace {

// FCC, a = 1, unit masses, force stiffnesses k_n, k_s on NN bonds (and k2, central, on 2NN bonds).
System fcc(double kn, double ks, double k2 = 0.0) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 4, k2 != 0.0);
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const double area = bond_section(bond_radius(s, b)).area;
    const bool nn = bond_branch(s, static_cast<std::uint32_t>(b)).norm() < 0.8;
    s.bonds.kn[b] = (nn ? kn : k2) / area;
    s.bonds.ks[b] = (nn ? ks : 0.0) / area;
  }
  s.model.bond.moment_factor = 0.0;
  return s;
}

// Bend stiffness k_b = moment_factor · k_n I/A = moment_factor · k_n R²/4 (bonds/parallel_bond.hpp).
double moment_factor_for_bend(double k_bend, double kn, const System& s) {
  const double R = s.elements.radius[0];
  return 4.0 * k_bend / (kn * R * R);
}

StabilityReport check(const System& s) {
  StabilitySettings settings;
  settings.iterations = 600;
  return check_stability(s, settings);
}

// T3: k_n = 68.55, k_s = 6.85, ΔC = (17.6, 53.18, 0) GPa·a (an indefinite ΔC), small bend springs.
System copper_local_strain_t3() {
  System s = fcc(68.55, 6.85);
  s.model.bond.moment_factor = moment_factor_for_bend(0.01 * 68.55 * std::pow(s.elements.radius[0], 2), 68.55, s);
  s.model.manybody.type = ManyBodyType::local_strain;
  s.model.manybody.dC11 = 17.6;
  s.model.manybody.dC12 = 53.18;
  s.model.manybody.dC44 = 0.0;
  backend::refresh_manybody(s);
  return s;
}

// T3 negative control: Cu by pairs only, k_n = 89.6, k_s = −14.2, plus the volumetric K' = 17.6,
// bend springs 0.1.
System copper_pair_only_t3() {
  System s = fcc(89.6, -14.2);
  s.model.bond.moment_factor = moment_factor_for_bend(0.1, 89.6, s);
  s.model.manybody.type = ManyBodyType::volumetric;
  s.model.manybody.K_v = 17.6;
  backend::refresh_manybody(s);
  return s;
}

}  // namespace

TEST(Stability, CentralFccHighestModeIsTheXPoint) {
  // T8: ω²_max = 8 k/m at X; the rotations carry no stiffness (zero modes, not instabilities).
  const StabilityReport r = check(fcc(1.0, 0.0));
  EXPECT_NEAR(r.lambda_max, 8.0, 1e-6);
  EXPECT_TRUE(r.stable);
  EXPECT_NEAR(r.lambda_min, 0.0, 1e-6);
  EXPECT_EQ(r.dofs, 6u * 256u - 3u);
}

TEST(Stability, ShearSpringsHighestModeIsTheUniformSpin) {
  // T8: k_s = k_n gives ω²_max = 40 k_n/m at Γ (all elements spinning together); the softest mode
  // on this grid is 1.1812 (the 6-dof dynamical matrix).
  const StabilityReport r = check(fcc(1.0, 1.0));
  EXPECT_NEAR(r.lambda_max, 40.0, 1e-5);
  EXPECT_NEAR(r.lambda_min, 1.181212623, 1e-5);
  EXPECT_TRUE(r.stable);
}

TEST(Stability, BornLimitOfSecondNeighbourSofteningT4) {
  // T4: k2/k1 = −0.24 stable, −0.30 unstable; on this grid the softest translational mode of −0.30
  // has ω² = −0.0142136 (the translational dynamical matrix).
  const StabilityReport soft = check(fcc(1.0, 0.0, -0.24));
  EXPECT_TRUE(soft.stable) << "lambda_min " << soft.lambda_min;
  const StabilityReport unstable = check(fcc(1.0, 0.0, -0.30));
  EXPECT_FALSE(unstable.stable);
  EXPECT_NEAR(unstable.lambda_min, -0.0142135624, 1e-6);
}

TEST(Stability, CopperLocalStrainModelWithRotationsIsStableT3) {
  const StabilityReport r = check(copper_local_strain_t3());
  EXPECT_TRUE(r.stable) << "lambda_min " << r.lambda_min;
  EXPECT_GT(r.lambda_min, 0.0);
}

TEST(Stability, CopperPairOnlyFitIsUnstableT3NegativeControl) {
  // T3 negative control: Cu by pairs only, k_n = 89.6, k_s = −14.2, plus the volumetric K' = 17.6,
  // bend springs 0.1. the 6-dof dynamical matrix gives ω²_min = −521.7 on this grid with twist springs 0.1;
  // here the twist spring is moment_factor · k_s J < 0.1, which can only lower the spectrum.
  const StabilityReport r = check(copper_pair_only_t3());
  EXPECT_FALSE(r.stable);
  EXPECT_LT(r.lambda_min, -521.7);
}

TEST(Stability, StaticSolveMeetsTheUnstableModeOfTheT3NegativeControl) {
  // The elastic probe's relaxation (a conjugate-gradient solve) from the same random displacement: on
  // the unstable negative control it meets negative curvature and says so; on the stable model it
  // does not.
  const auto solve_displaced = [](System s) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1e-4, 1e-4);
    for (Vec3& x : s.elements.x) x += Vec3(u(rng), u(rng), u(rng));
    return solve_static(s, StaticSettings{});
  };
  const StaticResult unstable = solve_displaced(copper_pair_only_t3());
  EXPECT_TRUE(unstable.negative_curvature);
  const StaticResult stable = solve_displaced(copper_local_strain_t3());
  EXPECT_FALSE(stable.negative_curvature);
}
