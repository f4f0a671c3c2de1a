// SPDX-License-Identifier: MIT
// Best-fit local strain and D²min against docs/derivations.md §8 T12 (FCC 12-neighbour shell, a = 1) and
// the exactness of the least-squares fit under any affine map.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "demcp/analysis/local_strain.hpp"

namespace demcp {
namespace {

// The 12 nearest neighbours of an FCC site, a = 1: permutations of (±½, ±½, 0).
std::vector<Vec3> fcc_shell() {
  std::vector<Vec3> v;
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      v.emplace_back(0.5 * s1, 0.5 * s2, 0.0);
      v.emplace_back(0.5 * s1, 0.0, 0.5 * s2);
      v.emplace_back(0.0, 0.5 * s1, 0.5 * s2);
    }
  return v;
}

std::vector<Vec3> mapped(const std::vector<Vec3>& X, const Mat3& F) {
  std::vector<Vec3> x;
  for (const Vec3& v : X) x.push_back(F * v);
  return x;
}

void expect_all_zero(const LocalStrain& s) {
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.F, Mat3::Zero());
  EXPECT_EQ(s.E_green, Mat3::Zero());
  EXPECT_EQ(s.shear_von_mises, 0.0);
  EXPECT_EQ(s.volumetric, 0.0);
  EXPECT_EQ(s.d2min, 0.0);
}

// T12: simple shear F_xy = γ = 0.02. Exact: E_xy = γ/2, E_yy = γ²/2, η = sqrt(γ²/4 + γ⁴/12).
TEST(LocalStrain, SimpleShearFccShell) {
  const auto X = fcc_shell();
  const double g = 0.02;
  Mat3 F = Mat3::Identity();
  F(0, 1) = g;
  const auto x = mapped(X, F);
  const LocalStrain s = local_strain(X.data(), x.data(), 12);
  ASSERT_TRUE(s.valid);
  EXPECT_LT((s.F - F).norm(), 1e-12);
  EXPECT_NEAR(s.E_green(0, 1), 0.010000, 1e-12);
  EXPECT_NEAR(s.E_green(1, 0), 0.010000, 1e-12);
  EXPECT_NEAR(s.E_green(1, 1), 2.0e-4, 1e-12);
  EXPECT_NEAR(s.E_green(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(s.shear_von_mises, std::sqrt(g * g / 4 + g * g * g * g / 12), 1e-12);
  EXPECT_NEAR(s.shear_von_mises, 0.0100007, 5e-8);  // T12, printed to 7 digits
  EXPECT_NEAR(s.volumetric, g * g / 6, 1e-12);
  EXPECT_NEAR(s.d2min, 0.0, 1e-12);
}

// T12: uniaxial F = diag(1.01, 1, 1). E_xx = (1.01² − 1)/2 = 0.01005, η = E_xx/√3.
TEST(LocalStrain, UniaxialStretchFccShell) {
  const auto X = fcc_shell();
  const Mat3 F = Vec3(1.01, 1.0, 1.0).asDiagonal();
  const auto x = mapped(X, F);
  const LocalStrain s = local_strain(X.data(), x.data(), 12);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.E_green(0, 0), 0.010050, 1e-12);
  EXPECT_NEAR(s.shear_von_mises, 0.01005 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.shear_von_mises, 0.005802, 5e-7);  // T12, printed to 4 digits
  EXPECT_NEAR(s.volumetric, 0.01005 / 3, 1e-12);
  EXPECT_NEAR(s.d2min, 0.0, 1e-12);
}

// T12: one neighbour k displaced by δ on top of an affine field. The fit absorbs the part h_kk δ
// with leverage h_kk = X_kᵀ V⁻¹ X_k = ½/2 = ¼, so D²min = (1 − h_kk)|δ|² = 0.75|δ|² = 1.05e-5.
TEST(LocalStrain, OneDisplacedNeighbourGivesThreeQuartersDeltaSquared) {
  const auto X = fcc_shell();
  Mat3 F;
  F << 1.003, 0.002, -0.001, 0.001, 0.998, 0.004, -0.002, 0.0015, 1.001;
  auto x = mapped(X, F);
  const Vec3 delta(0.003, -0.001, 0.002);
  x[5] += delta;
  const LocalStrain s = local_strain(X.data(), x.data(), 12);
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.d2min, 0.75 * delta.squaredNorm(), 1e-9 * 1.05e-5);
  EXPECT_NEAR(s.d2min, 1.0500e-5, 1e-9 * 1.05e-5);
  // The macroscopic variant sees all of δ, and the best fit can only do better.
  EXPECT_NEAR(d2min_affine(X.data(), x.data(), 12, F), delta.squaredNorm(), 1e-9 * 1.4e-5);
}

// Least squares reproduces any affine map exactly on any non-degenerate neighbour set.
TEST(LocalStrain, AffineMapRecoveredOnRandomNeighbours) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 4 + trial % 9;
    std::vector<Vec3> X;
    for (int k = 0; k < n; ++k) X.emplace_back(u(rng), u(rng), u(rng));
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += 0.3 * u(rng);
    const auto x = mapped(X, F);
    const LocalStrain s = local_strain(X.data(), x.data(), n);
    ASSERT_TRUE(s.valid);
    EXPECT_LT((s.F - F).norm(), 1e-12);
    EXPECT_LT((s.E_green - 0.5 * (F.transpose() * F - Mat3::Identity())).norm(), 1e-12);
    EXPECT_NEAR(s.d2min, 0.0, 1e-12);
  }
}

// The macroscopic D²min of an affine field measured against the identity is Σ|G X|² = tr(G V Gᵀ),
// and V = 2I on the FCC shell, so it is 2|G|² for G = F − I.
TEST(LocalStrain, MacroscopicD2minAgainstIdentity) {
  const auto X = fcc_shell();
  Mat3 F = Mat3::Identity();
  F(0, 1) = 0.02;
  F(2, 2) = 0.99;
  const auto x = mapped(X, F);
  const Mat3 G = F - Mat3::Identity();
  EXPECT_NEAR(d2min_affine(X.data(), x.data(), 12, Mat3::Identity()), 2 * G.squaredNorm(), 1e-15);
  EXPECT_NEAR(d2min_affine(X.data(), x.data(), 12, F), 0.0, 1e-15);
}

TEST(LocalStrain, FewerThanThreeNeighboursIsInvalid) {
  const auto X = fcc_shell();
  const auto x = mapped(X, 1.01 * Mat3::Identity());
  for (int n = 0; n < 3; ++n) expect_all_zero(local_strain(X.data(), x.data(), n));
}

// Coplanar neighbours leave V singular: the fit is undetermined normal to the plane.
TEST(LocalStrain, CoplanarNeighboursAreInvalid) {
  const std::array<Vec3, 6> X = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0),
                                 Vec3(0.5, 0.5, 0), Vec3(-0.3, 0.7, 0)};
  std::array<Vec3, 6> x = X;
  for (Vec3& v : x) v *= 1.01;
  expect_all_zero(local_strain(X.data(), x.data(), 6));
  // Tilting the plane rigidly keeps it degenerate whatever its orientation.
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::array<Vec3, 6> Xr;
  for (int k = 0; k < 6; ++k) Xr[k] = R * X[k];
  expect_all_zero(local_strain(Xr.data(), x.data(), 6));
}

// The degeneracy criterion compares quantities of the same units, so it does not depend on the
// length unit: the FCC shell at a = 3.6e-10 m (Cu) and at a = 1e-4 m is as valid as at a = 1.
TEST(LocalStrain, ValidityIndependentOfLengthUnit) {
  for (double a : {3.6e-10, 1e-4, 1.0, 1e3}) {
    auto X = fcc_shell();
    for (Vec3& v : X) v *= a;
    Mat3 F = Mat3::Identity();
    F(0, 1) = 0.02;
    const auto x = mapped(X, F);
    const LocalStrain s = local_strain(X.data(), x.data(), 12);
    ASSERT_TRUE(s.valid) << "a = " << a;
    EXPECT_NEAR(s.E_green(0, 1), 0.01, 1e-12);
  }
}

}  // namespace
}  // namespace demcp
