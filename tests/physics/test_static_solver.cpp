// SPDX-License-Identifier: MIT
// The static solver of the elastic probe (loading/linear_response.hpp): conjugate gradient on the
// Hessian-vector products of the engine's forces. It must reach the same equilibrium as damped
// dynamics (the relaxation it replaces), lower the stiffness (the relaxed state minimises the energy
// the affine one only bounds: C_affine − C is positive semidefinite) and give the same bits on any
// thread count.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <vector>

#include "../support/systems.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/loading/linear_response.hpp"
#include "demcp/manybody/voigt.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"

using namespace demcp;

namespace {

// The default material's random periodic cell of 1 200 elements, as `demcp elastic` builds it.
System random_cell() { return build_assembly(probe_config(default_config({}))).system; }

double unbalanced_ratio(const System& s) { return s.measures.mean_unbalanced_force / s.measures.mean_bond_force; }

System strained(const System& reference, int component, double h) {
  System s = reference;
  s.model.bond.rules.break_in_tension = s.model.bond.rules.break_in_shear = false;
  s.model.bond.rewiring = false;
  const Mat3 F = Mat3::Identity() + voigt_strain(component, h);
  for (Vec3& p : s.elements.x) p = F * p;
  s.cell.H = F * s.cell.H;
  evaluate_forces(s, true);
  return s;
}

// An FCC lattice with random bond stiffnesses: its C relaxes non-affinely, as a random packing's does.
System disordered_fcc(int cells) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, cells);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> kn(0.5, 1.5);
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const double area = bond_section(bond_radius(s, b)).area;
    s.bonds.kn[b] = kn(rng) / area;
    s.bonds.ks[b] = 0.3 * s.bonds.kn[b];
  }
  return s;
}

// The default material's simple cubic lattice with spheroid anisotropy in a grain at Bunge Euler
// angles (30, 40, 70)°: the bonds' shear stiffness depends on their direction in the crystal frame, so
// an affine strain leaves every element balanced in force but not in moment, and the lattice relaxes
// by rotating its elements alone.
System rotated_anisotropic_lattice() {
  return build_assembly(probe_config(default_config({"packing.type=sc", "specimen.shape=periodic",
                                                     "anisotropy.type=spheroid", "grains.orientation=fixed",
                                                     "grains.euler_deg=[30, 40, 70]"})))
      .system;
}

// Largest unbalanced force or moment (as M/R) of a free element over the mean bond force: the test's
// own measure of rest, so that the reference below does not rest on the engine's.
double largest_unbalance(const System& s) {
  double worst = 0, bond_force = 0;
  for (std::size_t e = 0; e < s.elements.size(); ++e)
    worst = std::max({worst, s.elements.force[e].norm(), s.elements.torque[e].norm() / s.elements.radius[e]});
  for (std::size_t b = 0; b < s.bonds.size(); ++b) bond_force += s.bonds.force_j[b].norm();
  return worst / (bond_force / static_cast<double>(s.bonds.size()));
}

StiffnessMeasurement probe_on_threads(const System& s, int threads) {
  const int before = demcp::threads::current_threads();
  demcp::threads::configure_threads(threads);
  const StiffnessMeasurement m = measure_stiffness(s, ProbeSettings{});
  demcp::threads::configure_threads(before);
  return m;
}

}  // namespace

TEST(StaticSolver, ReachesTheEquilibriumOfDampedDynamics) {
  // One tensile and one shear state of the random cell, relaxed by both: the stresses must agree to
  // the accuracy the relaxation tolerance gives (residual forces ~1e-8 of the mean bond force).
  const System reference = random_cell();
  constexpr double h = 1e-5, tolerance = 1e-8;
  for (int component : {0, 5}) {
    const System affine = strained(reference, component, h);
    System cg = affine;
    const StaticResult r = solve_static(cg, {.tolerance = tolerance});
    EXPECT_LT(r.residual, tolerance);
    System dyn = affine;
    scale_inertia_to_timestep(dyn, dyn.dt, 0.5);
    int steps = 0;
    while (unbalanced_ratio(dyn) > tolerance && steps < 50000) {
      for (int n = 0; n < 49; ++n) step(dyn, false);
      step(dyn, true);
      steps += 50;
    }
    ASSERT_LT(unbalanced_ratio(dyn), tolerance) << "damped dynamics did not relax";
    const Mat3 s_cg = love_weber_stress(cg), s_dyn = love_weber_stress(dyn), s_aff = love_weber_stress(affine);
    const double relaxation = (s_aff - s_dyn).norm();
    EXPECT_GT(relaxation, 1e-3 * s_dyn.norm());  // the non-affine part is really there
    EXPECT_LT((s_cg - s_dyn).norm(), 1e-6 * s_dyn.norm())
        << "component " << component << ": " << steps << " steps against " << r.iterations << " iterations";
  }
}

TEST(StaticSolver, RelaxesRotationsOfALatticeBalancedInForce) {
  // Reference: the relaxed stresses at ±h of damped dynamics (equal local time steps), run until no
  // element carries more than 1e-10 of the mean bond force or moment; C_J from their central difference.
  const System reference = rotated_anisotropic_lattice();
  ASSERT_EQ(reference.elements.size(), 64u);
  const StiffnessMeasurement m = measure_stiffness(reference, ProbeSettings{});
  EXPECT_LT(m.worst_residual, ProbeSettings{}.relax_tolerance);
  constexpr double h = 1e-5;
  for (int J = 0; J < 6; ++J) {
    Vec6 relaxed[2];
    for (int side = 0; side < 2; ++side) {
      System dyn = strained(reference, J, side == 0 ? h : -h);
      scale_inertia_to_timestep(dyn, dyn.dt, 0.5);
      int steps = 0;
      while (largest_unbalance(dyn) > 1e-10 && steps < 200000) {
        for (int n = 0; n < 100; ++n) step(dyn, false);
        steps += 100;
      }
      ASSERT_LT(largest_unbalance(dyn), 1e-10) << "damped dynamics did not relax component " << J;
      const Mat3 sigma = love_weber_stress(dyn);
      relaxed[side] << sigma(0, 0), sigma(1, 1), sigma(2, 2), sigma(1, 2), sigma(0, 2), sigma(0, 1);
    }
    const Vec6 column = (relaxed[0] - relaxed[1]) / (2 * h);
    // The relaxation is there (measured: C55 and C66 fall by 12 % and 10 %) and the probe finds it.
    if (J == 4 || J == 5) {
      EXPECT_LT(column(J), 0.95 * m.C_unrelaxed(J, J)) << "C" << J + 1 << J + 1;
    }
    EXPECT_LT((m.C.col(J) - column).norm(), 1e-3 * column.norm())
        << "column " << J << ": probe C_JJ " << m.C(J, J) << " Pa, damped dynamics " << column(J) << " Pa";
  }
}

TEST(StaticSolver, RelaxationLowersTheStiffness) {
  const StiffnessMeasurement m = measure_stiffness(random_cell(), ProbeSettings{});
  EXPECT_LT(m.worst_residual, ProbeSettings{}.relax_tolerance);
  EXPECT_FALSE(m.negative_curvature);
  const Eigen::SelfAdjointEigenSolver<Mat6> softening(mandel_form(m.C_unrelaxed - m.C));
  EXPECT_GT(softening.eigenvalues().minCoeff(), -1e-6 * m.C.norm());
  EXPECT_GT(softening.eigenvalues().maxCoeff(), 1e-2 * m.C.norm());
}

TEST(StaticSolver, ProbeSaysWhenItsRelaxationWasCutShort) {
  const System cell = random_cell();
  ProbeSettings few;
  few.max_iterations = 5;  // the default cell needs about 80 per strain component
  EXPECT_FALSE(measure_elastic(cell, few).relaxed);
  const ElasticReport full = measure_elastic(cell, ProbeSettings{});
  EXPECT_TRUE(full.relaxed);
  EXPECT_FALSE(full.negative_curvature);
}

TEST(StaticSolver, SameBitsOnOneAndTwoThreads) {
  // 864 elements: the probe's 6 strain components run in parallel, one per thread.
  const System small = disordered_fcc(6);
  const StiffnessMeasurement m = probe_on_threads(small, 1);
  EXPECT_LT(m.C(3, 3), (1 - 1e-3) * m.C_unrelaxed(3, 3));  // the solver has work to do
  const Mat6 two = probe_on_threads(small, 2).C;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_EQ(m.C(i, j), two(i, j)) << "C" << i + 1 << j + 1;
  // 5 324 elements (> 4 096): one solve whose stages run in parallel.
  const System large = strained(disordered_fcc(11), 3, 1e-5);
  const int threads = demcp::threads::current_threads();
  std::vector<System> solved(2, large);
  for (int t : {1, 2}) {
    demcp::threads::configure_threads(t);
    const StaticResult r = solve_static(solved[t - 1], {});
    EXPECT_LT(r.residual, StaticSettings{}.tolerance);
  }
  demcp::threads::configure_threads(threads);
  for (std::size_t e = 0; e < large.elements.size(); ++e) ASSERT_EQ(solved[0].elements.x[e], solved[1].elements.x[e]) << e;
}
