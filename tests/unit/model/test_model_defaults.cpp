// SPDX-License-Identifier: MIT
// The parameter table is the only source of the Model's defaults: a default-constructed Model (as
// every System starts with) holds the same values as the Model built from a Config at its defaults.
#include <gtest/gtest.h>

#include <variant>

#include "demcp/config/config.hpp"
#include "demcp/model/system.hpp"
#include "demcp/simulation/assembly.hpp"

using namespace demcp;

namespace {

void expect_same(const Model& a, const Model& b) {
  EXPECT_EQ(a.bond.modulus, b.bond.modulus);
  EXPECT_EQ(a.bond.stiffness_ratio, b.bond.stiffness_ratio);
  EXPECT_EQ(a.bond.radius_multiplier, b.bond.radius_multiplier);
  EXPECT_EQ(a.bond.moment_factor, b.bond.moment_factor);
  EXPECT_EQ(a.bond.moment_contribution, b.bond.moment_contribution);
  EXPECT_EQ(a.bond.tensile_strength, b.bond.tensile_strength);
  EXPECT_EQ(a.bond.shear_strength, b.bond.shear_strength);
  EXPECT_EQ(a.bond.rules.break_in_tension, b.bond.rules.break_in_tension);
  EXPECT_EQ(a.bond.rules.break_in_shear, b.bond.rules.break_in_shear);
  EXPECT_EQ(a.bond.rules.tan_friction, b.bond.rules.tan_friction);
  EXPECT_EQ(a.bond.reform, b.bond.reform);
  EXPECT_EQ(a.bond.reform_limit, b.bond.reform_limit);
  EXPECT_EQ(a.bond.gap_tolerance, b.bond.gap_tolerance);
  EXPECT_EQ(a.bond.rewiring, b.bond.rewiring);
  EXPECT_EQ(a.bond.rewiring_interval, b.bond.rewiring_interval);
  EXPECT_EQ(a.hardening.scheme, b.hardening.scheme);
  EXPECT_EQ(a.hardening.self_increment, b.hardening.self_increment);
  EXPECT_EQ(a.hardening.neighbour_increment, b.hardening.neighbour_increment);
  EXPECT_EQ(a.hardening.alpha, b.hardening.alpha);
  EXPECT_EQ(a.hardening.h0, b.hardening.h0);
  EXPECT_EQ(a.hardening.cutoff, b.hardening.cutoff);
  EXPECT_EQ(a.hardening.saturation_strength, b.hardening.saturation_strength);
  EXPECT_EQ(a.damping.local, b.damping.local);
  EXPECT_EQ(a.damping.viscous, b.damping.viscous);
  EXPECT_EQ(a.contact.enabled, b.contact.enabled);
  EXPECT_EQ(a.contact.modulus, b.contact.modulus);
  EXPECT_EQ(a.manybody.type, b.manybody.type);
  EXPECT_EQ(a.manybody.K_v, b.manybody.K_v);
  EXPECT_EQ(a.manybody.dC11, b.manybody.dC11);
  EXPECT_EQ(a.manybody.dC12, b.manybody.dC12);
  EXPECT_EQ(a.manybody.dC44, b.manybody.dC44);
  EXPECT_EQ(a.manybody.solid_fraction, b.manybody.solid_fraction);
  EXPECT_EQ(a.normal_law.index(), b.normal_law.index());
  EXPECT_EQ(a.shear_law.index(), b.shear_law.index());
  EXPECT_EQ(a.grain_g.size(), b.grain_g.size());
  EXPECT_EQ(a.boundary_bonds, b.boundary_bonds);
  EXPECT_EQ(a.density, b.density);
}

}  // namespace

TEST(ModelDefaults, DefaultModelIsTheConfiguredDefault) { expect_same(Model{}, model_from_config(Config())); }

TEST(ModelDefaults, SystemStartsWithTheTableDefaults) {
  const System s;
  expect_same(s.model, model_from_config(Config()));
  // The key that had drifted (0.3 in the Model, 0.1 in the table).
  EXPECT_EQ(s.model.bond.reform_limit, Config().get_real("bonds.reform_limit"));
}
