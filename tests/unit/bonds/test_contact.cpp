// SPDX-License-Identifier: MIT
// Compression-only contact (docs/model.md §3): repulsion k·overlap along the line of centres between
// unbonded overlapping elements, nothing in tension, nothing while a bond still holds the pair.
#include <gtest/gtest.h>

#include "../../support/systems.hpp"
#include "demcp/bonds/contact.hpp"
#include "demcp/dynamics/step.hpp"

using namespace demcp;

TEST(Contact, LawIsCompressionOnly) {
  const double k = contact_stiffness(200e9, 1e-4, 2e-4);
  EXPECT_DOUBLE_EQ(k, 200e9 * M_PI * 1e-8 / 3e-4);
  const Vec3 f = contact_force(k, Vec3(2.9e-4, 0, 0), 1e-4, 2e-4);  // overlap 1e-5
  EXPECT_NEAR(f.x(), k * 1e-5, 1e-9 * k * 1e-5);  // pushes j away from i
  EXPECT_EQ(contact_force(k, Vec3(3.1e-4, 0, 0), 1e-4, 2e-4).norm(), 0.0);
}

TEST(Contact, ActsOnlyOnUnbondedPairsThroughTheStep) {
  System s = fixtures::bonded_pair(0.5);
  s.model.contact.enabled = true;
  s.model.contact.modulus = 1e3;
  s.elements.x[1].x() -= 0.01;  // overlap 0.01
  evaluate_forces(s, false);
  // The intact bond carries the pair in compression; contact adds nothing.
  const double k_bond = s.bonds.kn[0] * bond_section(bond_radius(s, 0)).area;
  EXPECT_NEAR(s.elements.force[1].x(), k_bond * 0.01, 1e-9 * k_bond);  // at rest, so local damping is zero
  s.bonds.state[0] = BondState::failed;
  evaluate_forces(s, false);
  const double k = contact_stiffness(1e3, 0.5, 0.5);
  EXPECT_NEAR(s.elements.force[1].x(), k * 0.01, 1e-12 * k);
  EXPECT_NEAR(s.elements.force[0].x(), -k * 0.01, 1e-12 * k);  // Newton's third law
}
