// SPDX-License-Identifier: MIT
// Rewiring (docs/model.md §5): a pair that comes within the bonding gap gets exactly one bond, stress-free,
// with the stiffness of its direction in the grains' crystal frame; pairs beyond the gap, already
// bonded, or failed for good get none.
#include <gtest/gtest.h>

#include <cmath>

#include "../../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/bonds/rewiring.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"

using namespace demcp;

namespace {

constexpr double R = 0.5;     // every radius
constexpr double tol = 0.1;   // bonding gap: 0.1 × mean radius = 0.05
constexpr double beta = 1.5;  // cubic harmonic of the normal stiffness, 1 + β(Σ n_k⁴ − 3/5)

// k̄n / k̄n₀ of the law, written out (not through direction_factor).
double harmonic(const Vec3& n) { return 1 + beta * (std::pow(n.x(), 4) + std::pow(n.y(), 4) + std::pow(n.z(), 4) - 0.6); }

// Element pairs along a tilted direction, each pair far from the others, unit masses, at rest, two grains:
// (0, 1) in grain 0 at gap 0.04 (inside), (2, 3) across grains 0 and 1 at gap 0.01 (inside),
// (4, 5) at gap 0.06 (outside), (6, 7) bonded at assembly then pushed to gap 0.02,
// (8, 9) bonded, failed for good, at gap 0.03.
struct Scene {
  System s;
  Vec3 n;
};

Scene scene() {
  Scene sc;
  System& s = sc.s;
  sc.n = Vec3(1.0, 2.0, 0.5).normalized();
  const double gaps[5] = {0.04, 0.01, 0.06, 0.0, 0.0};
  s.elements.resize(10);
  for (int p = 0; p < 5; ++p) {
    const Vec3 origin(10.0 * p, 0, 0);
    s.elements.x[2 * p] = origin;
    s.elements.x[2 * p + 1] = origin + (2 * R + gaps[p]) * sc.n;
  }
  for (double& r : s.elements.radius) r = R;
  s.elements.x_ref = s.elements.x;
  fixtures::set_unit_masses(s);
  for (std::size_t e = 0; e < 10; ++e) s.elements.grain[e] = 0;
  s.elements.grain[3] = 1;
  s.model.grain_g = {sample_to_crystal(quat_from_bunge(0.3, 0.7, 1.1)), sample_to_crystal(quat_from_bunge(2.0, 0.4, 0.2))};
  s.model.normal_law = make_cubic_harmonic_law(beta);
  s.model.bond.modulus = 1.0;
  s.model.bond.gap_tolerance = tol;
  s.model.bond.rewiring = true;
  s.model.bond.rewiring_interval = 1;
  add_bond(s, 6, 7, {0, 0, 0});
  add_bond(s, 8, 9, {0, 0, 0});
  s.bonds.state[1] = BondState::failed;
  build_adjacency(s);
  s.elements.x[7] = s.elements.x[6] + (2 * R + 0.02) * sc.n;
  s.elements.x[9] = s.elements.x[8] + (2 * R + 0.03) * sc.n;
  s.dt = 1e-3;
  return sc;
}

}  // namespace

TEST(Rewiring, BondsExactlyThePairsWithinTheGapThatHaveNoBond) {
  Scene sc = scene();
  System& s = sc.s;
  step(s, false);  // rewiring every step
  ASSERT_EQ(s.bonds.size(), 4u);
  EXPECT_EQ(s.counters.created, 2u);
  EXPECT_EQ(s.bonds.i[2], 0u);
  EXPECT_EQ(s.bonds.j[2], 1u);
  EXPECT_EQ(s.bonds.i[3], 2u);
  EXPECT_EQ(s.bonds.j[3], 3u);
  EXPECT_EQ(s.bonds.state[1], BondState::failed);  // failed for good stays failed
  // Already bonded now: a second pass creates nothing.
  step(s, false);
  EXPECT_EQ(s.bonds.size(), 4u);
  EXPECT_EQ(s.counters.created, 2u);
  // The new bonds are in the per-element lists the gather walks.
  EXPECT_EQ(s.adjacency.offset[1] - s.adjacency.offset[0], 1u);
  EXPECT_EQ(s.adjacency.entries[s.adjacency.offset[1]], 2u * 2 + 1);
}

TEST(Rewiring, NewBondHasTheDirectionLawStiffnessAndNoForce) {
  Scene sc = scene();
  System& s = sc.s;
  backend::collect_rewiring_pairs(s);
  ASSERT_EQ(s.rewiring.new_pairs.size(), 2u);
  ASSERT_EQ(create_rewired_bonds(s), 2u);
  const double kn0 = 1.0 / (2 * R);
  // Within grain 0: the law at n in grain 0's crystal frame; across grains: the mean of both grains'.
  EXPECT_NEAR(s.bonds.kn[2], kn0 * harmonic(s.model.grain_g[0] * sc.n), 1e-12 * kn0);
  EXPECT_NEAR(s.bonds.kn[3], kn0 * 0.5 * (harmonic(s.model.grain_g[0] * sc.n) + harmonic(s.model.grain_g[1] * sc.n)),
              1e-12 * kn0);
  EXPECT_DOUBLE_EQ(s.bonds.ks[2], kn0 / s.model.bond.stiffness_ratio);  // isotropic shear law
  EXPECT_DOUBLE_EQ(s.bonds.tensile_strength[2], s.model.bond.tensile_strength);
  EXPECT_NEAR(s.bonds.rest_length[2], 2 * R + 0.04, 1e-14);
  EXPECT_NEAR(s.bonds.gap0[3], 0.01, 1e-15);
  // Stress-free where it was created: the next evaluation gives no force on the pair.
  evaluate_forces(s, false);
  const double scale = s.bonds.kn[2] * bond_section(bond_radius(s, 2)).area * tol * R;  // force at a gap-sized stretch
  for (std::uint32_t e : {0u, 1u, 2u, 3u}) EXPECT_LE(s.elements.force[e].norm(), 1e-12 * scale) << e;
  EXPECT_GT(s.elements.force[7].norm(), 1e-3 * scale);  // the stretched assembly bond does pull
}

TEST(Rewiring, OffCreatesNothing) {
  Scene sc = scene();
  sc.s.model.bond.rewiring = false;
  step(sc.s, false);
  EXPECT_EQ(sc.s.bonds.size(), 2u);
  EXPECT_EQ(sc.s.counters.created, 0u);
}

// The stiffness every new, re-formed or rewired bond gets across a grain boundary (bonds/network.cpp):
// the mean of both grains' laws, or with contact_grain the law of the grain whose element centre is
// nearer the contact point, R + gap/2 from either centre: the smaller element's (the first on a tie).
TEST(Rewiring, BoundaryBondTakesTheMeanOrTheContactGrainsLaw) {
  Scene sc = scene();
  System& s = sc.s;
  const double in0 = harmonic(s.model.grain_g[0] * sc.n), in1 = harmonic(s.model.grain_g[1] * sc.n);
  const double kn0 = 1.0 / (2 * R);
  EXPECT_NEAR(bond_stiffness(s, 2, 3, sc.n).kn, kn0 * 0.5 * (in0 + in1), 1e-12 * kn0);
  s.model.boundary_bonds = Model::BoundaryBonds::contact_grain;
  EXPECT_NEAR(bond_stiffness(s, 2, 3, sc.n).kn, kn0 * in0, 1e-12 * kn0);
  EXPECT_NEAR(bond_stiffness(s, 0, 1, sc.n).kn, kn0 * in0, 1e-12 * kn0);  // within a grain: its own law
  s.elements.radius[3] = 0.9 * R;
  const double kn0_small = 1.0 / (1.9 * R);
  EXPECT_NEAR(bond_stiffness(s, 2, 3, sc.n).kn, kn0_small * in1, 1e-12 * kn0);
  EXPECT_NEAR(bond_stiffness(s, 3, 2, sc.n).kn, kn0_small * in1, 1e-12 * kn0);
  EXPECT_GT(std::abs(in1 - in0), 0.05);  // the two grains' laws differ along n
}
