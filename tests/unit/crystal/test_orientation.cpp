// SPDX-License-Identifier: MIT
// Orientation conventions (DAMASK / Rowenhorst et al. 2015: passive, Bunge ZXZ,
// w >= 0, P = -1) and the rotation of Voigt stiffness tensors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "demcp/crystal/orientation.hpp"

namespace demcp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// DAMASK eu2qu with P = -1, written out from Rowenhorst et al. 2015, then the w >= 0 convention.
Quat damask_eu2qu(double phi1, double Phi, double phi2) {
  const double c = std::cos(0.5 * Phi), s = std::sin(0.5 * Phi);
  const double sigma = 0.5 * (phi1 + phi2), delta = 0.5 * (phi1 - phi2);
  Quat q(c * std::cos(sigma), s * std::cos(delta), s * std::sin(delta), c * std::sin(sigma));
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

// Rowenhorst et al. (2015) eu2om, the passive Bunge matrix.
Mat3 rowenhorst_eu2om(double phi1, double Phi, double phi2) {
  const double c1 = std::cos(phi1), s1 = std::sin(phi1), c = std::cos(Phi), s = std::sin(Phi);
  const double c2 = std::cos(phi2), s2 = std::sin(phi2);
  Mat3 g;
  g << c1 * c2 - s1 * s2 * c, s1 * c2 + c1 * s2 * c, s2 * s,  //
      -c1 * s2 - s1 * c2 * c, -s1 * s2 + c1 * c2 * c, c2 * s,  //
      s1 * s, -c1 * s, c;
  return g;
}

// Bunge angles spread over the whole range, from a simple deterministic sequence.
Vec3 test_angles(int i) {
  const double u = std::fmod(0.6180339887 * (i + 1), 1.0), v = std::fmod(0.7548776662 * (i + 1), 1.0);
  const double w = std::fmod(0.5698402910 * (i + 1), 1.0);
  return {2.0 * std::numbers::pi * u, std::acos(1.0 - 2.0 * v), 2.0 * std::numbers::pi * w};
}

TEST(Orientation, BungeReferenceValuesFromEcosystem) {
  const Quat q = quat_from_bunge(10 * kDeg, 20 * kDeg, 30 * kDeg);
  EXPECT_NEAR(q.w(), 0.9254, 1e-4);
  EXPECT_NEAR(q.x(), 0.1710, 1e-4);
  EXPECT_NEAR(q.y(), -0.0302, 1e-4);
  EXPECT_NEAR(q.z(), 0.3368, 1e-4);
  const Mat3 g = sample_to_crystal(q);
  EXPECT_NEAR(g(0, 0), 0.7713, 1e-4);
  EXPECT_NEAR(g(0, 1), 0.6131, 1e-4);
  EXPECT_NEAR(g(0, 2), 0.1710, 1e-4);
}

TEST(Orientation, AgreesWithDamaskEu2quAndRowenhorstEu2om) {
  for (int i = 0; i < 1000; ++i) {
    const Vec3 e = test_angles(i);
    const Quat q = quat_from_bunge(e[0], e[1], e[2]);
    const Quat ref = damask_eu2qu(e[0], e[1], e[2]);
    EXPECT_LT((q.coeffs() - ref.coeffs()).norm(), 1e-14) << i;
    EXPECT_GE(q.w(), 0.0);
    EXPECT_LT((sample_to_crystal(q) - rowenhorst_eu2om(e[0], e[1], e[2])).norm(), 1e-14) << i;
  }
}

// Passive meaning: after a rotation phi1 about Z the crystal x axis points along (cos phi1, sin phi1, 0)
// in the sample, so g maps that sample vector to crystal (1, 0, 0).
TEST(Orientation, MatrixMapsSampleVectorsToCrystalFrame) {
  const double phi1 = 35 * kDeg;
  const Mat3 g = sample_to_crystal(quat_from_bunge(phi1, 0.0, 0.0));
  EXPECT_LT((g * Vec3(std::cos(phi1), std::sin(phi1), 0.0) - Vec3::UnitX()).norm(), 1e-15);
}

TEST(Orientation, MatrixIsProperOrthogonal) {
  for (int i = 0; i < 1000; ++i) {
    const Mat3 g = sample_to_crystal(random_orientation(7, i));
    EXPECT_LT((g * g.transpose() - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(g.determinant(), 1.0, 1e-14);
  }
}

// Euler angles are not unique at Phi = 0 or pi, so the round trip compares matrices.
TEST(Orientation, RoundTripEulerQuatMatrixEuler) {
  for (int i = 0; i < 1000; ++i) {
    const Quat q = random_orientation(42, i);
    const Vec3 e = bunge_from_quat(q);
    ASSERT_GE(e[0], 0.0);
    ASSERT_LE(e[0], 2.0 * std::numbers::pi);
    ASSERT_GE(e[1], 0.0);
    ASSERT_LE(e[1], std::numbers::pi);
    ASSERT_GE(e[2], 0.0);
    ASSERT_LE(e[2], 2.0 * std::numbers::pi);
    const Mat3 back = sample_to_crystal(quat_from_bunge(e[0], e[1], e[2]));
    EXPECT_LT((back - sample_to_crystal(q)).norm(), 1e-10) << i;
  }
  for (int i = 0; i < 1000; ++i) {
    const Vec3 e = test_angles(i);
    const Mat3 g = rowenhorst_eu2om(e[0], e[1], e[2]);
    const Vec3 e2 = bunge_from_quat(quat_from_bunge(e[0], e[1], e[2]));
    EXPECT_LT((rowenhorst_eu2om(e2[0], e2[1], e2[2]) - g).norm(), 1e-10) << i;
  }
}

// At Phi = 0 only phi1 + phi2 is defined, at Phi = pi only phi1 - phi2 (DAMASK qu2eu returns phi2 = 0).
TEST(Orientation, DegenerateEulerAngles) {
  const Vec3 a = bunge_from_quat(quat_from_bunge(0.3, 0.0, 0.2));
  EXPECT_NEAR(a[0], 0.5, 1e-14);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_EQ(a[2], 0.0);
  const Vec3 b = bunge_from_quat(quat_from_bunge(0.5, std::numbers::pi, 0.2));
  EXPECT_NEAR(b[0], 0.3, 1e-12);
  EXPECT_NEAR(b[1], std::numbers::pi, 1e-12);
  EXPECT_NEAR(b[2], 0.0, 1e-12);
  const Vec3 c = bunge_from_quat(quat_from_bunge(0.3, 1e-9, 0.2));
  EXPECT_LT((rowenhorst_eu2om(c[0], c[1], c[2]) - rowenhorst_eu2om(0.3, 1e-9, 0.2)).norm(), 1e-14);
}

// Haar measure: every entry of g has mean 0 and second moment 1/3 (E g_ij^4 = 1/5). Tolerances are
// 5 standard errors of the N-sample mean.
TEST(Orientation, RandomOrientationIsUniform) {
  constexpr int n = 20000;
  Mat3 mean = Mat3::Zero(), second = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    const Quat q = random_orientation(2024, i);
    ASSERT_GE(q.w(), 0.0);
    ASSERT_NEAR(q.norm(), 1.0, 1e-15);
    const Mat3 g = sample_to_crystal(q);
    mean += g / n;
    second += g.cwiseProduct(g) / n;
  }
  const double tol_mean = 5.0 * std::sqrt(1.0 / 3.0 / n);
  const double tol_second = 5.0 * std::sqrt((1.0 / 5.0 - 1.0 / 9.0) / n);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(mean(i, j), 0.0, tol_mean) << i << j;
      EXPECT_NEAR(second(i, j), 1.0 / 3.0, tol_second) << i << j;
    }
}

TEST(Orientation, RandomOrientationDependsOnlyOnSeedAndIndex) {
  std::vector<Quat> forward, backward(100);
  for (int i = 0; i < 100; ++i) forward.push_back(random_orientation(5, i));
  for (int i = 99; i >= 0; --i) backward[i] = random_orientation(5, i);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(forward[i].coeffs(), backward[i].coeffs());
  EXPECT_NE(random_orientation(5, 0).coeffs(), random_orientation(6, 0).coeffs());
  EXPECT_NE(random_orientation(5, 0).coeffs(), random_orientation(5, 1).coeffs());
}

Mat6 isotropic_voigt(double lambda, double mu) { return cubic_voigt(lambda + 2.0 * mu, lambda, mu); }

Mat6 random_symmetric_stiffness() {
  Mat6 A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = std::sin(1.7 * i + 0.3 * j * j + 0.1);
  return A * A.transpose() + Mat6::Identity();
}

TEST(VoigtRotation, IsotropicIsInvariant) {
  const Mat6 C = isotropic_voigt(1.3e11, 0.7e11);
  for (int i = 0; i < 20; ++i) {
    const Mat6 Cr = rotate_voigt_stiffness(C, sample_to_crystal(random_orientation(3, i)));
    EXPECT_LT((Cr - C).norm(), 1e-12 * C.norm());
  }
}

// A cubic crystal rotated 45 deg about [001]: C'11 = (C11+C12)/2 + C44, C'12 = (C11+C12)/2 - C44,
// C'66 = (C11-C12)/2, and C33, C13, C44 unchanged.
TEST(VoigtRotation, CubicAbout001By45Degrees) {
  const double C11 = 168.4, C12 = 121.4, C44 = 75.4;
  const Mat3 R = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()).toRotationMatrix();
  const Mat6 Cr = rotate_voigt_stiffness(cubic_voigt(C11, C12, C44), R);
  const double tol = 1e-12 * C11;
  EXPECT_NEAR(Cr(0, 0), 0.5 * (C11 + C12) + C44, tol);
  EXPECT_NEAR(Cr(1, 1), 0.5 * (C11 + C12) + C44, tol);
  EXPECT_NEAR(Cr(0, 1), 0.5 * (C11 + C12) - C44, tol);
  EXPECT_NEAR(Cr(5, 5), 0.5 * (C11 - C12), tol);
  EXPECT_NEAR(Cr(2, 2), C11, tol);
  EXPECT_NEAR(Cr(0, 2), C12, tol);
  EXPECT_NEAR(Cr(3, 3), C44, tol);
  EXPECT_NEAR(Cr(4, 4), C44, tol);
  EXPECT_NEAR(Cr(0, 5), 0.0, tol);
}

TEST(VoigtRotation, RotationThenInverseIsIdentity) {
  const Mat6 C = random_symmetric_stiffness();
  const Mat3 R = sample_to_crystal(random_orientation(11, 0));
  const Mat6 back = rotate_voigt_stiffness(rotate_voigt_stiffness(C, R), R.transpose());
  EXPECT_LT((back - C).norm(), 1e-12 * C.norm());
}

// Strain energy is a scalar: 1/2 e.C e in the old frame equals 1/2 e'.C' e' with eps' = R eps R^T.
// This checks the engineering-shear convention (gamma = 2 eps) end to end.
TEST(VoigtRotation, PreservesStrainEnergy) {
  const Mat6 C = random_symmetric_stiffness();
  Mat3 eps;
  eps << 1.0, 0.3, -0.2, 0.3, -0.5, 0.7, -0.2, 0.7, 0.4;
  const auto voigt = [](const Mat3& e) {
    Vec6 v;
    v << e(0, 0), e(1, 1), e(2, 2), 2 * e(1, 2), 2 * e(0, 2), 2 * e(0, 1);
    return v;
  };
  for (int i = 0; i < 10; ++i) {
    const Mat3 R = sample_to_crystal(random_orientation(13, i));
    const Vec6 e = voigt(eps), er = voigt(R * eps * R.transpose());
    const double w = e.dot(C * e), wr = er.dot(rotate_voigt_stiffness(C, R) * er);
    EXPECT_NEAR(wr, w, 1e-12 * std::abs(w));
  }
}

}  // namespace
}  // namespace demcp
