// SPDX-License-Identifier: MIT
// The critical time step after stiffness is added during a run: contacts (the compression-only
// contact that takes over from a failed bond) and bonds created by rewiring.
#include <gtest/gtest.h>

#include <cmath>

#include "../../support/systems.hpp"
#include "demcp/bonds/contact.hpp"
#include "demcp/dynamics/step.hpp"

using namespace demcp;

namespace {
// Two free unit masses of radius 0.5 bonded along x with the model's own bond stiffness (λ̄ = 0.9, so
// the contact, of full radius, is 1/λ̄² stiffer than the bond's normal spring), contact on.
System pair_with_contact() {
  System s = fixtures::bonded_pair(0.5);
  s.model.bond.radius_multiplier = 0.9;
  s.model.bond.moment_factor = 0;
  s.bonds.kn[0] = s.model.bond.modulus / 1.0;  // Ē / (Ri + Rj)
  s.bonds.ks[0] = s.bonds.kn[0] / s.model.bond.stiffness_ratio;
  s.model.contact.enabled = true;
  s.model.contact.modulus = s.model.bond.modulus;
  return s;
}
}  // namespace

// Once the bond fails, the pair touching is an oscillator on the contact spring k_c with reduced mass
// m/2: central differences are stable for dt < 2/ω = √(2m/k_c), the estimate must not exceed it (it
// equals it: √2 √(m/k_c)). While the bond holds, the estimate already allows for that contact.
TEST(Timestep, CriticalStepForeseesTheContactOfAFailedBond) {
  System s = pair_with_contact();
  const double kc = contact_stiffness(s.model.contact.modulus, 0.5, 0.5);
  const double exact = std::sqrt(2.0 / kc);  // m = 1
  const double intact = critical_timestep(s);
  EXPECT_LE(intact, exact * (1 + 1e-12));
  s.model.contact.enabled = false;
  EXPECT_GT(critical_timestep(s), 1.05 * exact);  // the bond alone is softer: kn A = λ̄² k_c
  s.model.contact.enabled = true;
  s.bonds.state[0] = BondState::failed;
  EXPECT_NEAR(critical_timestep(s), exact, 1e-12 * exact);
  EXPECT_NEAR(element_critical_timestep(s, 0), exact, 1e-12 * exact);
}

// Rewiring bonds a third element to the pair's element 1, which then has two bonds: its critical step
// falls by √2, and the step that came from the safety factor must follow it.
TEST(Timestep, RewiringLowersTheTimeStepToTheNewCriticalStep) {
  System s = fixtures::bonded_pair(0.5);
  s.elements.resize(3);
  s.elements.x[2] = Vec3(2.0, 0, 0);  // touching element 1, not bonded
  s.elements.radius[2] = 0.5;
  s.elements.x_ref = s.elements.x;
  fixtures::set_unit_masses(s);
  build_adjacency(s);
  const double before = critical_timestep(s);
  constexpr double safety = 0.5;
  s.dt = safety * before;
  s.dt_fraction = safety;
  s.model.bond.rewiring = true;
  s.model.bond.rewiring_interval = 1;
  evaluate_forces(s, false);
  step(s, false);
  ASSERT_EQ(s.bonds.size(), 2u) << "rewiring did not bond the third element";
  const double after = critical_timestep(s);
  EXPECT_LT(after, 0.8 * before);
  EXPECT_NEAR(s.dt, safety * after, 1e-12 * s.dt);
  // Without the fraction (a run forced past the critical step) it is left alone.
  System fixed = s;
  fixed.dt = 1.0;
  fixed.dt_fraction = 0;
  limit_timestep_to_new_bonds(fixed, 1);
  EXPECT_EQ(fixed.dt, 1.0);
}
