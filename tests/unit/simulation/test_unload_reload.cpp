// SPDX-License-Identifier: MIT
// The pieces of unload-reload and of the lateral strain, alone: the grips' turn, the schedule's
// states and their checkpoint, the gauge section's surface and its radial strain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/unloading.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

TensileRig rig_at_speed(double v, double ramp) {
  TensileRig rig;
  rig.velocity = v;
  rig.ramp_time = ramp;
  return rig;
}

TEST(GripTurn, BlendsTheDirectionByAHalfCosineAndLeavesThePullAsItWas) {
  TensileRig rig = rig_at_speed(2.0, 1.0);
  // Untouched: the start-up ramp's speed to the bit, after it the full speed.
  EXPECT_EQ(grip_speed(rig, 0.25), 2.0 * 0.5 * (1.0 - std::cos(M_PI * 0.25)));
  EXPECT_EQ(grip_speed(rig, 5.0), 2.0);
  rig.turn = {.since = 3.0, .from = 1.0, .to = -1.0};
  EXPECT_EQ(grip_direction(rig, 3.0), 1.0);
  EXPECT_NEAR(grip_direction(rig, 3.5), 0.0, 1e-15);  // half way through the turn the grips stand still
  EXPECT_NEAR(grip_direction(rig, 3.25), std::cos(M_PI * 0.25), 1e-15);
  EXPECT_EQ(grip_direction(rig, 4.0), -1.0);
  EXPECT_EQ(grip_speed(rig, 7.0), -2.0);
  // A turn's net travel is zero: the grips come back to where they turned, at the opposite speed.
  double travel = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) travel += grip_speed(rig, 3.0 + (k + 0.5) / n) / n;
  EXPECT_NEAR(travel, 0.0, 1e-12);
}

TEST(UnloadSchedule, TurnsBackAtEachStrainAndForwardAtTheStressFraction) {
  TensileRig rig = rig_at_speed(1.0, 1.0);
  UnloadSchedule u({0.01, 0.03}, 0.25);
  std::size_t index = 0;
  double t = 10;
  auto record = [&](double strain, double stress) { u.at_record({strain, strain, stress}, index++, t += 1, rig); };
  record(0.005, 100);
  EXPECT_EQ(rig.turn.to, 1.0);
  EXPECT_FALSE(u.in_excursion());
  record(0.0102, 200);  // past 0.01: the grips turn back
  EXPECT_EQ(rig.turn.to, -1.0);
  EXPECT_EQ(rig.turn.since, t);
  EXPECT_TRUE(u.in_excursion());
  record(0.0101, 120);
  EXPECT_EQ(rig.turn.to, -1.0);
  record(0.0099, 49);  // below 0.25 of 200: forward again
  EXPECT_EQ(rig.turn.to, 1.0);
  EXPECT_TRUE(u.in_excursion());
  record(0.0101, 150);
  EXPECT_TRUE(u.in_excursion());
  EXPECT_FALSE(u.on_envelope(4));
  record(0.0103, 210);  // past the turn's strain: the excursion is over
  EXPECT_FALSE(u.in_excursion());
  EXPECT_TRUE(u.on_envelope(1));
  EXPECT_TRUE(u.on_envelope(5));
  ASSERT_EQ(u.branches().size(), 1u);
  EXPECT_EQ(u.branches()[0].start, 1u);
  EXPECT_EQ(*u.branches()[0].end, 3u);
  EXPECT_EQ(*u.branches()[0].rejoin, 5u);
  // The checkpoint's state gives back the same schedule, mid-branch too.
  record(0.031, 300);
  UnloadSchedule back({0.01, 0.03}, 0.25);
  back.restore(u.save(), "test");
  EXPECT_EQ(back.save(), u.save());
  EXPECT_TRUE(back.in_excursion());
  EXPECT_THROW(UnloadSchedule({0.01}, 0.25).restore(u.save(), "test"), InputError);  // more branches than strains
  EXPECT_THROW(back.restore(nlohmann::json::object(), "test"), InputError);
}

// Rings of elements about the z axis at radii 0, 1.2, 2.4 and 3.6 (radius 0.5, so one mean diameter
// is 1), 13 layers 1 apart; the extensometer's markers are the layers at z = -4 and 4.
struct Rings {
  System s;
  TensileRig rig;
  std::size_t outer_between_markers = 0;
};

Rings rings() {
  Rings r;
  std::vector<Vec3> x;
  for (int layer = -6; layer <= 6; ++layer)
    for (double radius : {0.0, 1.2, 2.4, 3.6}) {
      const int around = radius == 0 ? 1 : static_cast<int>(std::round(2 * M_PI * radius));
      for (int k = 0; k < around; ++k) {
        const double a = 2 * M_PI * k / around + 0.1 * layer;
        x.emplace_back(radius * std::cos(a), radius * std::sin(a), layer);
        if (radius == 3.6 && std::abs(layer) <= 4) ++r.outer_between_markers;
        const auto id = static_cast<std::uint32_t>(x.size() - 1);
        if (layer == -4) r.rig.marker_low.push_back(id);
        if (layer == 4) r.rig.marker_high.push_back(id);
      }
    }
  r.s.elements.resize(x.size());
  r.s.elements.x = x;
  r.s.elements.x_ref = x;
  for (double& radius : r.s.elements.radius) radius = 0.5;
  return r;
}

TEST(LateralGauge, IsTheOuterShellBetweenTheMarkers) {
  Rings r = rings();
  const LateralGauge g = lateral_gauge(r.s, r.rig, true);
  EXPECT_EQ(g.ids.size(), r.outer_between_markers);
  for (std::size_t k = 0; k < g.ids.size(); ++k) {
    EXPECT_NEAR(r.s.elements.x_ref[g.ids[k]].head<2>().norm(), 3.6, 1e-12);
    EXPECT_LE(std::abs(r.s.elements.x_ref[g.ids[k]].z()), 4.0);
  }
  EXPECT_EQ(lateral_strain(r.s, g), 0.0);  // at the start, exactly
}

TEST(LateralGauge, ReadsZeroForARigidMotionAndTheStrainOfAUniformContraction) {
  Rings r = rings();
  const LateralGauge g = lateral_gauge(r.s, r.rig, true);
  // A rotation about the axis and a translation: no strain.
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (Vec3& p : r.s.elements.x) p = Vec3(c * p.x() - sn * p.y() + 0.3, sn * p.x() + c * p.y() - 0.8, p.z() + 0.2);
  EXPECT_NEAR(lateral_strain(r.s, g), 0.0, 1e-15);
  // A lateral contraction of 0.3 % about the moved axis, with an axial stretch and the inner elements
  // squeezed more: the surface's radial strain is the contraction's.
  for (Vec3& p : r.s.elements.x) {
    const double f = std::hypot(p.x() - 0.3, p.y() + 0.8) < 3 ? 0.99 : 0.997;
    p = Vec3(0.3 + f * (p.x() - 0.3), -0.8 + f * (p.y() + 0.8), 1.01 * p.z());
  }
  EXPECT_NEAR(lateral_strain(r.s, g), -0.003, 1e-14);
}

TEST(LateralGauge, OfABoxIsItsFourSideFaces) {
  // A 7 x 5 grid of elements 1 apart in 9 layers: the faces are the grid's border.
  System s;
  TensileRig rig;
  std::vector<Vec3> x;
  for (int z = -4; z <= 4; ++z)
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 5; ++j) {
        x.emplace_back(i - 3.0, j - 2.0, z);
        if (z == -3) rig.marker_low.push_back(static_cast<std::uint32_t>(x.size() - 1));
        if (z == 3) rig.marker_high.push_back(static_cast<std::uint32_t>(x.size() - 1));
      }
  s.elements.resize(x.size());
  s.elements.x = s.elements.x_ref = x;
  for (double& radius : s.elements.radius) radius = 0.45;  // one diameter 0.9 < the spacing: one layer of the border
  const LateralGauge g = lateral_gauge(s, rig, false);
  EXPECT_EQ(g.ids.size(), 7u * (7 * 5 - 5 * 3));
  for (Vec3& p : s.elements.x) p = Vec3(0.998 * p.x(), 0.998 * p.y(), p.z());
  EXPECT_NEAR(lateral_strain(s, g), -0.002, 1e-14);
}

}  // namespace
}  // namespace demcp
