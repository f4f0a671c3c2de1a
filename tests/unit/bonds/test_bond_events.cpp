// SPDX-License-Identifier: MIT
// Failure exactly at σ_c and τ_c; reformation below δ_max and permanent failure beyond it (docs/model.md §5);
// hardening increments of the three schemes.
#include <gtest/gtest.h>

#include "../../support/systems.hpp"
#include "demcp/bonds/events.hpp"
#include "demcp/bonds/failure.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/neighbor/pair_search.hpp"

using namespace demcp;

TEST(BondFailure, TensionExactlyAtStrength) {
  StrengthRules rules;
  EXPECT_EQ(failure_mode(rules, 100.0, 0.0, 100.0, 100.0, 1e9), FailureMode::tension);
  EXPECT_EQ(failure_mode(rules, std::nextafter(100.0, 0.0), 0.0, 100.0, 100.0, 1e9), FailureMode::none);
  rules.break_in_tension = false;
  EXPECT_EQ(failure_mode(rules, 1e12, 0.0, 1e12, 100.0, 1e9), FailureMode::none);
}

TEST(BondFailure, ShearExactlyAtStrengthWithFriction) {
  StrengthRules rules;
  rules.tan_friction = 0.5;
  // τ_c = c - (F_n/A) tan φ: compression (negative normal stress) raises the shear limit.
  EXPECT_EQ(failure_mode(rules, -40.0, 70.0, -40.0, 1e9, 50.0), FailureMode::shear);
  EXPECT_EQ(failure_mode(rules, -40.0, std::nextafter(70.0, 0.0), -40.0, 1e9, 50.0), FailureMode::none);
  rules.break_in_shear = false;
  EXPECT_EQ(failure_mode(rules, 0.0, 1e12, 0.0, 1e9, 50.0), FailureMode::none);
}


TEST(BondEvents, ReformsBelowDeltaMaxAndFailsForGoodBeyond) {
  // δ_max = reform_limit × mean radius = 0.2 × 0.5 = 0.1.
  const double opening = 0.05;
  {
    System s = fixtures::bonded_pair(0.5);
    s.model.bond.reform_limit = 0.2;
    const double kn_area = s.bonds.kn[0];
    s.bonds.tensile_strength[0] = 0.5 * kn_area * opening;  // below the stress this opening gives
    s.elements.x[1].x() += opening;
    evaluate_forces(s, false);
    ASSERT_EQ(s.bonds.failing[0], static_cast<std::uint8_t>(FailureMode::tension));
    s.bond_events.flagged = {0};
    apply_bond_events(s);
    EXPECT_EQ(s.bonds.state[0], BondState::intact);
    EXPECT_EQ(s.bonds.times_reformed[0], 1);
    EXPECT_EQ(s.counters.reformed, 1u);
    EXPECT_EQ(s.counters.broken_tension, 1u);
    EXPECT_DOUBLE_EQ(s.bonds.rest_length[0], 1.0 + opening);  // re-created stress-free where it is
    evaluate_forces(s, false);
    EXPECT_NEAR(bond_normal_force(s, 0), 0.0, 1e-12);
  }
  {
    System s = fixtures::bonded_pair(0.5);
    s.model.bond.reform_limit = 0.2;
    const double big = 0.15;  // beyond δ_max = 0.1
    s.bonds.tensile_strength[0] = 0.5 * s.bonds.kn[0] * big;
    s.elements.x[1].x() += big;
    evaluate_forces(s, false);
    s.bond_events.flagged = {0};
    apply_bond_events(s);
    EXPECT_EQ(s.bonds.state[0], BondState::failed);
    EXPECT_EQ(s.counters.failed_permanently, 1u);
    evaluate_forces(s, false);
    EXPECT_EQ(s.elements.force[1].norm(), 0.0);  // a failed bond carries nothing
  }
}

TEST(BondEvents, ReformLimitMeasuresAccumulatedSlip) {
  EXPECT_TRUE(may_reform(0.0, 0.099, 0.1));
  EXPECT_FALSE(may_reform(0.0, 0.1, 0.1));
  EXPECT_FALSE(may_reform(0.1, 0.0, 0.1));
}

namespace {

// Element 1 of a bonded pair slides across the bond (along y) by `total`, in small steps with a force
// evaluation each, as the bond's slip accumulates during a run.
void slide(System& s, double total, int steps) {
  for (int k = 0; k < steps; ++k) {
    s.elements.x[1].y() += total / steps;
    evaluate_forces(s, false);
  }
}

// Fails bond 0 of the pair in shear now and applies the event.
void fail_in_shear(System& s) {
  s.bonds.shear_strength[0] = 0;
  evaluate_forces(s, false);
  ASSERT_EQ(s.bonds.failing[0], static_cast<std::uint8_t>(FailureMode::shear));
  s.bond_events.flagged = {0};
  apply_bond_events(s);
}

}  // namespace

TEST(BondEvents, DeltaMaxIsTestedOnTheNetSlipSoSlipThatReversesMayReform) {
  // δ_max = 0.2 × 0.5 = 0.1 (docs/model.md §5). Sliding 0.08 out and 0.08 back is a path of 0.16 but no net
  // displacement from the bonded geometry: the bond re-forms. Sliding 0.12 one way fails it for good.
  const auto pair = [] {
    System s = fixtures::bonded_pair(0.5);
    s.model.bond.reform_limit = 0.2;
    s.bonds.tensile_strength[0] = s.bonds.shear_strength[0] = 1e30;
    return s;
  };
  {
    System s = pair();
    slide(s, 0.08, 40);
    EXPECT_NEAR(s.bonds.slip[0].norm(), 0.08, 0.08 * 1e-2);  // the slip follows the contact
    slide(s, -0.08, 40);
    // Each increment is exact to first order in its step: the way back leaves at most N Δ² = 1.6e-4.
    EXPECT_LT(s.bonds.slip[0].norm(), 1.6e-4);
    fail_in_shear(s);
    EXPECT_EQ(s.bonds.state[0], BondState::intact);
    EXPECT_EQ(s.counters.reformed, 1u);
  }
  {
    System s = pair();
    slide(s, 0.12, 60);
    fail_in_shear(s);
    EXPECT_EQ(s.bonds.state[0], BondState::failed);
    EXPECT_EQ(s.counters.failed_permanently, 1u);
  }
}

TEST(Hardening, ExponentialDecayAndReach) {
  // h = h0 exp(-α d/d̄): one diameter away with α = 2 gives 0.016 e^-2 (docs/model.md §5).
  EXPECT_NEAR(exponential_hardening(0.016, 2.0, 1.0, 1.0, 1e-5), 0.016 * std::exp(-2.0), 1e-15);
  const double reach = exponential_hardening_reach(0.016, 2.0, 1.0, 1e-5);
  EXPECT_NEAR(exponential_hardening(0.016, 2.0, reach * (1 - 1e-9), 1.0, 1e-5), 1e-5, 1e-12);
  EXPECT_EQ(exponential_hardening(0.016, 2.0, reach * (1 + 1e-6), 1.0, 1e-5), 0.0);
}

TEST(Hardening, SaturationStrengthBoundsTheStrength) {
  EXPECT_EQ(hardened_strength(100e6, 0.016, 0.0), 100e6 * 1.016);  // none: docs/model.md §5 as written
  EXPECT_NEAR(hardened_strength(100e6, 0.016, 400e6), 100e6 * (1 + 0.016 * 0.75), 1e-6);
  EXPECT_EQ(hardened_strength(400e6, 0.016, 400e6), 400e6);  // at τ_sat: no increase
  EXPECT_EQ(hardened_strength(500e6, 0.016, 400e6), 500e6);  // above (stronger from the start): none either
  // Repeated increments approach τ_sat from below and never pass it: each shrinks the gap by the factor
  // 1 - h τ/τ_sat, so 1000 of them leave about (1 - 0.016)^1000 ≈ 1e-7 of it.
  double tau = 100e6;
  for (int k = 0; k < 1000; ++k) {
    const double next = hardened_strength(tau, 0.016, 400e6);
    ASSERT_GT(next, tau);
    ASSERT_LT(next, 400e6);
    tau = next;
  }
  EXPECT_NEAR(tau, 400e6, 1e-6 * 400e6);
}

TEST(Hardening, NeighbourSchemeHardensSharedElementBondsOnly) {
  // A 4-element chain 0-1-2-3: bonds b0(0,1), b1(1,2), b2(2,3). Reforming b0 hardens b0 by h_self and
  // b1 (shares element 1) by h1; b2 only in the next-nearest variant.
  for (const auto scheme : {HardeningScheme::neighbour, HardeningScheme::next_nearest}) {
    System s;
    s.elements.resize(4);
    for (int k = 0; k < 4; ++k) {
      s.elements.x[static_cast<std::size_t>(k)] = Vec3(k, 0, 0);
      s.elements.radius[static_cast<std::size_t>(k)] = 0.5;
    }
    fixtures::set_unit_masses(s);
    s.model.bond.radius_multiplier = 1.0;
    add_bond(s, 0, 1, {0, 0, 0});
    add_bond(s, 1, 2, {0, 0, 0});
    add_bond(s, 2, 3, {0, 0, 0});
    build_adjacency(s);
    s.model.hardening.scheme = scheme;
    const double c = s.bonds.shear_strength[0];
    harden_around(s, 0, packing_scale(s.elements));
    EXPECT_DOUBLE_EQ(s.bonds.shear_strength[0], c * 1.016);
    EXPECT_DOUBLE_EQ(s.bonds.shear_strength[1], c * 1.002);
    EXPECT_DOUBLE_EQ(s.bonds.shear_strength[2], scheme == HardeningScheme::next_nearest ? c * 1.002 : c);
  }
}

TEST(Hardening, ExponentialSchemeInAPeriodicCellUsesTheNearestImage) {
  // 6³ FCC cell (lattice constant 1, cell 6 wide), α = 2: reach ln(h0/cutoff) d̄/α = 2.6 < 3, half the
  // cell. The bond whose centre is nearest the cell's corner hardens bonds on every side of it, most
  // across the boundary; each must get h0 exp(−α d/d̄) at its nearest-image distance d, as a loop over
  // all bonds gives.
  System s = fixtures::periodic_lattice(LatticeType::fcc, 6);
  s.model.hardening.scheme = HardeningScheme::exponential;
  s.model.hardening.alpha = 2;
  const HardeningModel& h = s.model.hardening;
  const double L = 6.0, mean_diameter = 2 * s.elements.radius[0];
  const auto centre = [&](std::uint32_t c) {
    const Vec3 xi = s.elements.x[s.bonds.i[c]];
    const Vec3 branch = s.elements.x[s.bonds.j[c]] - xi + s.cell.shift(s.bonds.image[c]);
    return Vec3(xi + 0.5 * branch);  // equal radii: the midpoint
  };
  const auto nearest = [&](Vec3 d) {
    for (int k = 0; k < 3; ++k) d[k] -= L * std::round(d[k] / L);
    return d;
  };
  std::uint32_t b = 0;
  for (std::uint32_t c = 1; c < s.bonds.size(); ++c)
    if (nearest(centre(c)).norm() < nearest(centre(b)).norm()) b = c;
  const std::vector<double> before = s.bonds.shear_strength;
  harden_around(s, b, packing_scale(s.elements));
  int hardened = 0, across = 0;
  for (std::uint32_t c = 0; c < s.bonds.size(); ++c) {
    const Vec3 d = nearest(centre(c) - centre(b));
    const double inc = exponential_hardening(h.h0, h.alpha, d.norm(), mean_diameter, h.cutoff);
    EXPECT_NEAR(s.bonds.shear_strength[c], before[c] * (1 + inc), 1e-13 * before[c]) << "bond " << c;
    if (inc > 0) {
      ++hardened;
      if ((centre(c) - centre(b) - d).norm() > 1) ++across;
    }
  }
  EXPECT_GT(hardened, 100);
  EXPECT_GT(across, hardened / 4);  // the wrap is exercised
}
