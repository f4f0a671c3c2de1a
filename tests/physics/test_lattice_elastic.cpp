// SPDX-License-Identifier: MIT
// Elastic constants of periodic lattices through the whole probe pipeline (±h affine strain,
// relaxation, Love–Weber stress, central differences): docs/derivations.md §8 T1 and T15. For Bravais
// lattices the affine result is exact, so the tolerance is the 1e-6 relative of §8.
#include <gtest/gtest.h>

#include "../support/systems.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"

#include <nlohmann/json.hpp>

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

// `demcp elastic`'s headline constants (stiffness.json) are taken in the crystal frame only where the
// model has one. An FCC lattice of isotropic bonds is cubic in the sample frame, whatever grain 0's
// (random) orientation: affine and exact (Bravais), C11 = 2(k_n + k_s)/a, C12 = (k_n − k_s)/a,
// C44 = (k_n + k_s)/a, so C11 = 2 C44 and C12/C44 = (κ − 1)/(κ + 1) with κ = k_n/k_s = 2.5.
TEST(LatticeElastic, HeadlineFrameOfDemcpElastic) {
  const ElasticReport fcc = elastic_report(default_config({"packing.type=fcc", "specimen.shape=periodic"}));
  const nlohmann::json j = nlohmann::json::parse(stiffness_json(fcc));
  const double C11 = j.at("C11_Pa").get<double>(), C12 = j.at("C12_Pa").get<double>();
  const double C44 = j.at("C44_Pa").get<double>();
  EXPECT_EQ(j.value("frame", ""), "sample");
  EXPECT_NEAR(C11, fcc.C_sample(0, 0), 1e-9 * C11);
  EXPECT_NEAR(C11 / C44, 2.0, 1e-6);
  EXPECT_NEAR(C12 / C44, 1.5 / 3.5, 1e-6);
  EXPECT_LT(j.at("cubic_residual").get<double>(), 1e-6);
  // Two grains: no single crystal frame either.
  const ElasticReport poly = elastic_report(
      default_config({"packing.type=fcc", "specimen.shape=periodic", "grains.count=2", "anisotropy.type=spheroid"}));
  EXPECT_FALSE(poly.crystal_frame);
  EXPECT_EQ(poly.headline.C11, fit_cubic(poly.C_sample).C11);
  // One grain with a direction law: the crystal frame, grain 0's.
  const Config rotated = default_config({"packing.type=sc", "specimen.shape=periodic", "anisotropy.type=spheroid",
                                         "grains.orientation=fixed", "grains.euler_deg=[30, 40, 70]"});
  const ElasticReport sc = elastic_report(rotated);
  EXPECT_TRUE(sc.crystal_frame);
  EXPECT_EQ(nlohmann::json::parse(stiffness_json(sc)).value("frame", ""), "crystal");
  const Mat3 g = build_assembly(probe_config(rotated)).system.model.grain_g[0];
  EXPECT_EQ(sc.headline.C11, fit_cubic(rotate_voigt_stiffness(sc.C_sample, g)).C11);
}
