// SPDX-License-Identifier: MIT
// The parallel bond alone (docs/model.md §3): each of the four motions gives stiffness × imposed motion;
// objectivity under rigid rotation; balance of forces and moments; rim stresses.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "demcp/bonds/parallel_bond.hpp"

using namespace demcp;

namespace {
const double R = 0.5;
ParallelBondParams params() { return {3.0e3, 1.2e3, 0.4, 1.0, 1.0}; }
ParallelBondState rest() { return {2 * R, 0, Vec3::Zero(), 0, Vec3::Zero(), Vec3::Zero()}; }
ParallelBondInput motion(const Vec3& branch, const Vec3& dti = Vec3::Zero(), const Vec3& dtj = Vec3::Zero()) {
  return {branch, Vec3(2 * R, 0, 0), dti, dtj, R, R};
}
}  // namespace

TEST(ParallelBond, StretchGivesNormalStiffnessTimesOpening) {
  const auto p = params();
  const double A = bond_section(p.radius).area;
  const double d = 1e-4;
  const auto out = evaluate_parallel_bond(p, rest(), motion(Vec3(2 * R + d, 0, 0)));
  EXPECT_NEAR(out.next.fn, p.kn * A * d, 1e-12 * p.kn * A * d);
  // Tension pulls j back towards i.
  EXPECT_NEAR(out.force_j.x(), -p.kn * A * d, 1e-12 * p.kn * A * d);
  EXPECT_NEAR(out.sigma, p.kn * d, 1e-12 * p.kn * d);  // σ = F_n/A with no moment
}

TEST(ParallelBond, ShearGivesShearStiffnessTimesSlip) {
  const auto p = params();
  const double A = bond_section(p.radius).area;
  const double d = 1e-8;  // the bond axis turns by d/(2R): relative corrections are O(d/R)
  const auto out = evaluate_parallel_bond(p, rest(), motion(Vec3(2 * R, d, 0)));
  EXPECT_NEAR(out.next.fs.y(), -p.ks * A * d, 1e-6 * p.ks * A * d);
  EXPECT_NEAR(out.next.fs.norm(), p.ks * A * d, 1e-6 * p.ks * A * d);
  EXPECT_NEAR(out.tau, p.ks * d, 1e-6 * p.ks * d);
}

TEST(ParallelBond, TwistGivesShearStiffnessTimesPolarMoment) {
  const auto p = params();
  const double J = bond_section(p.radius).polar;
  const double phi = 1e-3;
  const auto out = evaluate_parallel_bond(p, rest(), motion(Vec3(2 * R, 0, 0), Vec3::Zero(), Vec3(phi, 0, 0)));
  EXPECT_NEAR(out.next.mt, -p.ks * J * phi, 1e-12 * p.ks * J * phi);
  EXPECT_NEAR(out.torque_j.x(), -p.ks * J * phi, 1e-12 * p.ks * J * phi);
  EXPECT_NEAR(out.tau, p.ks * J * phi * p.radius / J, 1e-12 * p.ks * phi * p.radius);
}

TEST(ParallelBond, BendGivesNormalStiffnessTimesInertia) {
  const auto p = params();
  const double I = bond_section(p.radius).inertia;
  const double phi = 1e-3;
  // Opposite rotations of i and j about y: pure bending, the contact points do not slip.
  const auto out = evaluate_parallel_bond(
      p, rest(), motion(Vec3(2 * R, 0, 0), Vec3(0, -0.5 * phi, 0), Vec3(0, 0.5 * phi, 0)));
  EXPECT_NEAR(out.next.mb.y(), -p.kn * I * phi, 1e-12 * p.kn * I * phi);
  EXPECT_NEAR(out.next.fs.norm(), 0.0, 1e-15);
  EXPECT_NEAR(out.sigma, p.kn * phi * p.radius, 1e-12 * p.kn * phi * p.radius);  // |M_b| R̄ / I
}

TEST(ParallelBond, MomentFactorScalesBendAndTwistOnly) {
  auto p = params();
  p.moment_factor = 0.25;
  const double phi = 1e-3;
  const auto out = evaluate_parallel_bond(p, rest(), motion(Vec3(2 * R, 0, 0), Vec3::Zero(), Vec3(phi, phi, 0)));
  const BondSection sec = bond_section(p.radius);
  EXPECT_NEAR(out.next.mt, -0.25 * p.ks * sec.polar * phi, 1e-12 * p.ks * sec.polar * phi);
}

TEST(ParallelBond, ForcesAndMomentsBalance) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto p = params();
  for (int trial = 0; trial < 100; ++trial) {
    ParallelBondState s = rest();
    s.fs = Vec3(0, u(rng), u(rng)) * 10;
    s.mb = Vec3(0, u(rng), u(rng));
    s.mt = u(rng);
    const Vec3 xi(u(rng), u(rng), u(rng));
    const Vec3 branch = Vec3(2 * R, 0, 0) + 1e-3 * Vec3(u(rng), u(rng), u(rng));
    const auto out = evaluate_parallel_bond(
        p, s, motion(branch, 1e-3 * Vec3(u(rng), u(rng), u(rng)), 1e-3 * Vec3(u(rng), u(rng), u(rng))));
    // Angular momentum about the origin: x_i × F_i + x_j × F_j + M_i + M_j = 0.
    const Vec3 total = xi.cross(-out.force_j) + (xi + branch).cross(out.force_j) + out.torque_i + out.torque_j;
    const double scale = out.force_j.norm() * R + out.torque_j.norm();
    EXPECT_LT(total.norm(), 1e-12 * scale);
    // The same balance gives the gather its torque on j (not stored per bond).
    EXPECT_LT((torque_on_j(out.torque_i, branch, out.force_j) - out.torque_j).norm(), 1e-12 * scale);
  }
}

TEST(ParallelBond, RigidRotationKeepsShearForceMagnitudeAndTurnsItWithThePair) {
  const auto p = params();
  ParallelBondState s = rest();
  s.fs = Vec3(0, 0.7, 0.3);
  s.mb = Vec3(0, -0.2, 0.5);
  s.fn = 0;
  // Rotate the loaded pair rigidly by 90° about z in 10 000 increments; both elements spin with it.
  const int steps = 10000;
  const double dphi = 0.5 * M_PI / steps;
  const Vec3 axis(0, 0, 1);
  Vec3 branch(2 * R, 0, 0);
  const double fs0 = s.fs.norm(), mb0 = s.mb.norm();
  for (int k = 0; k < steps; ++k) {
    const Vec3 next = Eigen::AngleAxisd(dphi, axis) * branch;
    const auto out = evaluate_parallel_bond(p, s, {next, branch, axis * dphi, axis * dphi, R, R});
    s = out.next;
    branch = next;
  }
  // The chord of each increment differs from the spin term by l dφ³/24 (third order), a residual slip
  // that the shear spring turns into at most steps · k_s A l dφ³/24 of spurious force.
  const double residual = steps * p.ks * bond_section(p.radius).area * 2 * R * std::pow(dphi, 3) / 24;
  EXPECT_NEAR(s.fs.norm(), fs0, 2 * residual);
  EXPECT_NEAR(s.mb.norm(), mb0, 1e-12 * mb0);
  const Vec3 expected = Eigen::AngleAxisd(0.5 * M_PI, axis) * Vec3(0, 0.7, 0.3);
  EXPECT_LT((s.fs - expected).norm(), 2 * residual);
  EXPECT_LT(residual, 1e-5 * fs0);
  EXPECT_NEAR(s.fn, 0.0, 1e-9);
}

TEST(ParallelBond, EnergyOfEachSpringIsHalfForceSquaredOverStiffness) {
  const auto p = params();
  const BondSection sec = bond_section(p.radius);
  ParallelBondState s = rest();
  s.fn = 2.0;
  EXPECT_NEAR(parallel_bond_energy(p, s), 0.5 * 4.0 / (p.kn * sec.area), 1e-15);
}

TEST(ParallelBond, TiltInPlaneIsTheRotationTakingTheOldAxisToTheNew) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (int k = 0; k < 100; ++k) {
    const Vec3 u = Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 w = (u + 0.3 * Vec3(g(rng), g(rng), g(rng))).normalized();
    Vec3 v = Vec3(g(rng), g(rng), g(rng));
    v -= u * u.dot(v);  // the stored vectors lie in the old contact plane
    const Vec3 exact = Eigen::Quaterniond::FromTwoVectors(u, w) * v;
    EXPECT_LT((tilt_in_plane<double>(v, tilt_between<double>(u, w)) - exact).norm(), 1e-14 * v.norm());
  }
}

TEST(ParallelBond, SpinSeriesIsCosAndSinToRoundOffUpToATenthOfARadian) {
  for (double angle : {0.0, 1e-9, -3e-6, 1e-3, 0.05, -0.1}) {
    const auto cs = spin_cos_sin(angle);
    EXPECT_NEAR(cs.c, std::cos(angle), 2e-16);
    EXPECT_NEAR(cs.s, std::sin(angle), 2e-16 * std::max(std::abs(angle), 1e-300));
  }
}

TEST(ParallelBond, SpinInPlaneIsTheRotationAboutTheAxis) {
  const Vec3 n = Vec3(1, 2, -2).normalized();
  Vec3 v(0.3, -0.1, 0.7);
  v -= n * n.dot(v);
  const double angle = 0.08;
  const Vec3 exact = Eigen::AngleAxisd(angle, n) * v;
  EXPECT_LT((spin_in_plane<double>(v, n, spin_cos_sin(angle)) - exact).norm(), 1e-15);
}
