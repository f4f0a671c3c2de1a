// SPDX-License-Identifier: MIT
// plasticity.model slip against the facts of crystal plasticity (docs/crystal_validation.md), in
// the cheapest form that still tests each: small single crystals of pair-bonded elements (isotropic
// elasticity, bond modulus 200 GPa), no hardening (h0 = 0) for a crisp yield, rate exponent 50.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "demcp/config/config.hpp"
#include "demcp/core/math.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/simulation/tensile_run.hpp"
#include "../support/cli.hpp"
#include "../support/curve.hpp"

using namespace demcp;
namespace fs = std::filesystem;

namespace {

using test::source_dir;

constexpr double crss = 100e6;

// A single crystal with the crystal direction d along the tensile axis z: the passive matrix g
// (sample -> crystal) has g e_z = (sin Φ sin φ2, sin Φ cos φ2, cos Φ) for Bunge angles (0, Φ, φ2).
std::string euler_of_axis(const Vec3& d) {
  const Vec3 u = d.normalized();
  const double rad = 180.0 / M_PI;
  return fmt::format("[0, {:.12g}, {:.12g}]", std::acos(u.z()) * rad, std::atan2(u.x(), u.y()) * rad);
}

using test::Curve;
using test::mean_stress;
using test::read_curve;

Curve run_crystal(const std::string& tag, const std::string& lattice, const Vec3& axis, double diameter,
                  double max_strain, double velocity = 2, nlohmann::json* summary = nullptr) {
  std::vector<std::string> overrides = {
      "manybody.type=none", "manybody.dC11=0", "manybody.dC12=0", "manybody.dC44=0", "material.density=7800",
      "bonds.modulus=200e9",
      "bonds.tensile_strength=1e12", "bonds.shear_strength=1e12",     "plasticity.lattice=" + lattice,
      fmt::format("plasticity.crss={}", crss), fmt::format("plasticity.saturation_crss={}", crss),
      "plasticity.hardening_modulus=0", "plasticity.rate_exponent=50", "grains.euler_deg=" + euler_of_axis(axis),
      fmt::format("specimen.gauge_diameter={}", diameter), fmt::format("loading.velocity={}", velocity), "loading.ramp_time=3e-6",
      fmt::format("loading.max_strain={}", max_strain), "output.record_every=10", "output.vtk=false",
      "output.plot=false"};
  const Config config =
      load_config((source_dir() / "examples" / "crystal" / "cu_single_crystal.yaml").string(), overrides);
  RunOptions options;
  options.out_dir = fs::temp_directory_path() / fmt::format("demcp_slip_validation_{}_{}", tag, getpid());
  options.quiet = true;
  fs::remove_all(options.out_dir);
  run_tensile_test(config, options);
  Curve c = read_curve(options.out_dir);
  if (summary) *summary = nlohmann::json::parse(std::ifstream(options.out_dir / "summary.json"));
  fs::remove_all(options.out_dir);
  return c;
}

}  // namespace

TEST(SlipValidation, SingleSlipCrystalFlowsAtTheCrssOnItsPrimarySystem) {
  // Schmid's law where one system carries the flow: an FCC crystal pulled along [123] slips on
  // (-111)[101], Schmid factor m = 7/15 = 0.467; without hardening its flow stress times m is ξ₀
  // (Schmid), to the rate sensitivity of the flow rule (n = 50, γ̇ near γ̇₀: about 1 %). 1 500
  // elements; measured flow·m/ξ₀ 1.010 at 0.8-0.95 % strain (0.962 without smoothing).
  const double m = 7.0 / 15.0;
  const Curve c = run_crystal("123", "fcc", Vec3(1, 2, 3), 3e-3, 0.01);
  const double flow = mean_stress(c, 0.008, 0.0095);
  std::cout << "[123] flow stress " << flow * 1e-6 << " MPa, flow m / xi0 " << flow * m / crss << "\n";
  EXPECT_NEAR(flow * m / crss, 1.0, 0.05);
  // Quasi-static: at half the loading rate (and so half γ̇₀, plasticity.reference_rate 0) the flow
  // stress is the same within 1 %. With a fixed γ̇₀ it would fall by 1 − 2^(−1/n) = 1.4 %. Measured
  // −0.96 % (−0.67 % without smoothing; the 5 300-element vertex crystals: −0.31 to −0.44 %).
  const double slow = mean_stress(run_crystal("123_slow", "fcc", Vec3(1, 2, 3), 3e-3, 0.01, 1.0), 0.008, 0.0095);
  std::cout << "at half the rate " << slow * 1e-6 << " MPa\n";
  EXPECT_NEAR(slow / flow, 1.0, 0.01);
}

TEST(SlipValidation, VertexOrientationsYieldInTheRatiosOfTheirSchmidFactors) {
  // Schmid's law where several systems share the flow (vertices of the yield surface: [001] 8
  // systems at m = 0.408, [011] 4 at 0.408, [111] 6 at 0.272): the flow stresses stand as 1/m,
  // σ[111]/σ[001] = 1.5 and σ[011]/σ[001] = 1, within the bounds of docs/crystal_validation.md
  // (±0.08 and ±0.05). 1 500 elements each; measured 1.466 and 1.025 with the default
  // plasticity.smoothing_passes 4 (1.345 for [111] with 0, the element's own stress), 1.478 and 1.020
  // on 5 300 elements.
  const double s001 = mean_stress(run_crystal("001", "fcc", Vec3(0, 0, 1), 3e-3, 0.01), 0.008, 0.0095);
  const double s011 = mean_stress(run_crystal("011", "fcc", Vec3(0, 1, 1), 3e-3, 0.01), 0.008, 0.0095);
  const double s111 = mean_stress(run_crystal("111", "fcc", Vec3(1, 1, 1), 3e-3, 0.01), 0.008, 0.0095);
  std::cout << "flow stress [001] " << s001 * 1e-6 << ", [011] " << s011 * 1e-6 << ", [111] " << s111 * 1e-6 << " MPa\n";
  EXPECT_NEAR(s111 / s001, 1.5, 0.08);
  EXPECT_NEAR(s011 / s001, 1.0, 0.05);
}

TEST(SlipValidation, SingleSlipCrystalTurnsItsAxisTowardTheSlipDirection) {
  // Lattice rotation in single slip: an FCC crystal along [123] slips on (-111)[101], and its tensile
  // axis, seen in the crystal frame, turns toward [101] in the plane of the two by L sin λ = L₀ sin λ₀
  // (λ the angle between the axis and the slip direction, L/L₀ = 1 + ε, ε the gauge's strain). After
  // 10 % grip strain the gauge's mean lattice orientation (summary.json gauge_orientation) puts the
  // axis within 1.5° of that (ε from the extensometer, which spans the same elements). Measured 0.36°:
  // the axis turned 4.03° of the 4.37° predicted (without smoothing 1.50°: 2.92° turned).
  nlohmann::json summary;
  const Curve c = run_crystal("123_rotation", "fcc", Vec3(1, 2, 3), 3e-3, 0.10, 2.0, &summary);
  const std::vector<double> q = summary.at("gauge_orientation").get<std::vector<double>>();
  const Vec3 axis = sample_to_crystal(Quat(q[0], q[1], q[2], q[3]).normalized()) * Vec3::UnitZ();
  const Vec3 axis0 = Vec3(1, 2, 3).normalized(), slip = Vec3(1, 0, 1).normalized();
  const double lambda0 = std::acos(axis0.dot(slip));
  const double lambda = std::asin(std::sin(lambda0) / (1 + c.strain.back()));
  const Vec3 across = (axis0 - axis0.dot(slip) * slip).normalized();
  const Vec3 expected = std::cos(lambda) * slip + std::sin(lambda) * across;
  const double off_deg = std::acos(std::clamp(axis.dot(expected), -1.0, 1.0)) * 180 / M_PI;
  const double turned_deg = std::acos(std::clamp(axis.dot(axis0), -1.0, 1.0)) * 180 / M_PI;
  std::cout << "gauge strain " << c.strain.back() << ": axis turned " << turned_deg << " deg, single slip "
            << (lambda0 - lambda) * 180 / M_PI << " deg; off it by " << off_deg << " deg\n";
  EXPECT_LT(off_deg, 1.5);
  EXPECT_GT(turned_deg, 2.0);  // it did turn (single slip: 4.4°)
}
