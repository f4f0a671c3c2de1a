// SPDX-License-Identifier: MIT
// Elastic constants of periodic lattices through the whole probe pipeline (±h affine strain,
// relaxation, Love–Weber stress, central differences): THEORY.md §8 T1 and T15. For Bravais lattices
// the affine result is exact, so the tolerance is the 1e-6 relative of §8.
#include <gtest/gtest.h>

#include "../support/systems.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"

using namespace demcp;

namespace {
struct Cubic {
  double C11, C12, C44;
};
Cubic probe(System s) {
  ProbeSettings ps;
  ps.strain = 1e-5;
  const StiffnessMeasurement m = measure_stiffness(s, ps);
  return {m.C(0, 0), m.C(0, 1), m.C(3, 3)};
}
void expect_cubic(const Cubic& c, double C11, double C12, double C44) {
  const double scale = 1e-6 * std::max({std::abs(C11), std::abs(C12), std::abs(C44)});
  EXPECT_NEAR(c.C11, C11, scale);
  EXPECT_NEAR(c.C12, C12, scale);
  EXPECT_NEAR(c.C44, C44, scale);
}
}  // namespace

TEST(LatticeElastic, T1_SimpleCubic) {
  System s = fixtures::periodic_lattice(LatticeType::sc, 4);
  fixtures::set_force_stiffness(s, 1.0, 0.0);
  expect_cubic(probe(s), 1.0, 0.0, 0.0);
  fixtures::set_force_stiffness(s, 1.0, 0.3);
  expect_cubic(probe(s), 1.0, 0.0, 0.15);
  fixtures::set_force_stiffness(s, 1.0, 1.0);
  expect_cubic(probe(s), 1.0, 0.0, 0.5);
}

TEST(LatticeElastic, T1_FaceCentredCubic) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 4);
  fixtures::set_force_stiffness(s, 1.0, 0.0);
  expect_cubic(probe(s), 2.0, 1.0, 1.0);
  fixtures::set_force_stiffness(s, 1.0, 0.3);
  expect_cubic(probe(s), 2.6, 0.7, 1.3);
  fixtures::set_force_stiffness(s, 1.0, 1.0);
  expect_cubic(probe(s), 4.0, 0.0, 2.0);
}

TEST(LatticeElastic, T1_SecondNeighbours) {
  System fcc = fixtures::periodic_lattice(LatticeType::fcc, 4, true);
  fixtures::set_force_stiffness(fcc, 1.0, 0.0);
  expect_cubic(probe(fcc), 6.0, 1.0, 1.0);
  System bcc = fixtures::periodic_lattice(LatticeType::bcc, 4, true);
  fixtures::set_force_stiffness(bcc, 1.0, 0.0);
  expect_cubic(probe(bcc), 8.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0);
}

TEST(LatticeElastic, T15_StressOfFccUnderUniaxialStrain) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 4);
  ASSERT_EQ(s.elements.size(), 256u);
  ASSERT_EQ(s.bonds.size(), 1536u);
  fixtures::set_force_stiffness(s, 1.0, 0.0);
  const Mat3 F = Mat3::Identity() + voigt_strain(1, 1e-5);
  System plus = s;
  for (Vec3& p : plus.elements.x) p = F * p;
  plus.cell.H = F * plus.cell.H;
  evaluate_forces(plus, false);
  const Mat3 sigma = love_weber_stress(plus);
  // One-sided strain: stresses carry O(h²) relative geometric terms, far below 1e-4.
  EXPECT_NEAR(sigma(0, 0), 1.0e-5, 1e-9);
  EXPECT_NEAR(sigma(2, 2), 1.0e-5, 1e-9);
  EXPECT_NEAR(sigma(1, 1), 2.0e-5, 1e-9);
  // Relaxation does not change a Bravais lattice.
  for (int k = 0; k < 200; ++k) step(plus, false);
  const Mat3 relaxed = love_weber_stress(plus);
  EXPECT_NEAR(relaxed(1, 1), 2.0e-5, 1e-9);
}
