// SPDX-License-Identifier: MIT
// The back-end's bond loop runs the bond law on SIMD lanes (core/lanes.hpp): every bond, in full
// blocks and in the partial last one, across periodic images, intact or failed, must get what the
// scalar law gives it, to round-off.
#include <gtest/gtest.h>

#include <random>

#include "../../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/bonds/failure.hpp"
#include "demcp/core/lanes.hpp"

using namespace demcp;

namespace {
double relative_difference(const Vec3& a, const Vec3& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); }
}  // namespace

TEST(BondLoop, EveryLaneGetsTheScalarBondLaw) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
  // One bond more, so that the count is odd and the last block of lanes is partial.
  add_bond(s, 0, 1 + static_cast<std::uint32_t>(s.elements.size()) / 2, {0, 0, 0});
  build_adjacency(s);
  ASSERT_NE(s.bonds.size() % Lanes::size(), 0u);
  fixtures::set_force_stiffness(s, 1.0, 0.4);
  Bonds& B = s.bonds;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  const auto random_vec = [&](double scale) -> Vec3 { return Vec3(g(rng), g(rng), g(rng)) * scale; };
  std::size_t periodic_bonds = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    B.fs[b] = random_vec(1e-3);
    B.mb[b] = random_vec(1e-4);
    B.slip[b] = random_vec(1e-4);
    B.mt[b] = 1e-4 * g(rng);
    // Strengths about the stress the motion below gives, so some bonds fail in each mode.
    B.tensile_strength[b] = 4e-3 * std::abs(g(rng));
    B.shear_strength[b] = 4e-3 * std::abs(g(rng));
    if (b % 7 == 3) B.state[b] = BondState::failed;
    periodic_bonds += B.image[b] != std::array<std::int8_t, 3>{0, 0, 0};
  }
  ASSERT_GT(periodic_bonds, 0u);
  for (std::size_t e = 0; e < s.elements.size(); ++e) {
    s.elements.x[e] += random_vec(2e-3);
    s.elements.omega[e] = random_vec(0.1);
  }
  const Bonds before = B;
  backend::evaluate_bonds(s);

  std::size_t failing[3] = {0, 0, 0};
  for (std::uint32_t b = 0; b < B.size(); ++b) {
    const std::uint32_t i = B.i[b], j = B.j[b];
    const double Ri = s.elements.radius[i], Rj = s.elements.radius[j];
    const Vec3 branch = s.elements.x[j] - s.elements.x[i] + s.cell.shift(B.image[b]);
    if (before.state[b] == BondState::failed) {
      // A failed bond keeps its history bit for bit and gives nothing.
      EXPECT_EQ(B.fs[b], before.fs[b]);
      EXPECT_EQ(B.mb[b], before.mb[b]);
      EXPECT_EQ(B.slip[b], before.slip[b]);
      EXPECT_EQ(B.mt[b], before.mt[b]);
      EXPECT_EQ(B.branch_prev[b], before.branch_prev[b]);
      EXPECT_EQ(B.force_j[b], Vec3::Zero());
      EXPECT_EQ(B.torque_i[b], Vec3::Zero());
      EXPECT_EQ(B.failing[b], 0);
      continue;
    }
    const ParallelBondParams p{before.kn[b], before.ks[b], bond_radius(s.model.bond.radius_multiplier, Ri, Rj),
                               s.model.bond.moment_factor, s.model.bond.moment_contribution};
    const ParallelBondState st{before.rest_length[b], 0.0, before.fs[b], before.mt[b], before.mb[b], before.slip[b]};
    const ParallelBondInput in{branch, before.branch_prev[b], s.elements.omega[i] * s.dt, s.elements.omega[j] * s.dt,
                               Ri, Rj};
    const ParallelBondOutput out = evaluate_parallel_bond(p, st, in);
    // The lanes and the scalar law may contract different products into fused multiply-adds:
    // a few units in the last place, amplified by the cancellations of the shear increment.
    const double tolerance = 1e-12;
    EXPECT_LT(relative_difference(B.fs[b], out.next.fs), tolerance) << "bond " << b;
    EXPECT_LT(relative_difference(B.mb[b], out.next.mb), tolerance) << "bond " << b;
    EXPECT_LT(relative_difference(B.slip[b], out.next.slip), tolerance) << "bond " << b;
    EXPECT_NEAR(B.mt[b], out.next.mt, tolerance * std::abs(out.next.mt)) << "bond " << b;
    EXPECT_LT(relative_difference(B.branch_prev[b], branch), tolerance) << "bond " << b;
    EXPECT_LT(relative_difference(B.force_j[b], out.force_j), tolerance) << "bond " << b;
    EXPECT_LT(relative_difference(B.torque_i[b], out.torque_i), tolerance) << "bond " << b;
    const FailureMode mode = failure_mode(s.model.bond.rules, out.sigma, out.tau, out.normal_stress,
                                          before.tensile_strength[b], before.shear_strength[b]);
    EXPECT_EQ(B.failing[b], static_cast<std::uint8_t>(mode)) << "bond " << b;
    ++failing[B.failing[b]];
  }
  // The strengths were drawn so that the test sees bonds of every outcome.
  EXPECT_GT(failing[0], 0u);
  EXPECT_GT(failing[1], 0u);
  EXPECT_GT(failing[2], 0u);
}
