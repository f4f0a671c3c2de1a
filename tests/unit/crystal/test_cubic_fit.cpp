// SPDX-License-Identifier: MIT
// Cubic fit, isotropic projection and polycrystal bounds against docs/derivations.md §3 / §8 T11.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

struct T11Row {
  const char* name;
  double C11, C12, C44, K, G_V, G_R, G_H, G_hs_lo, G_hs_hi, G_sc;
};

// docs/derivations.md §3 table (GPa), computed independently of this code.
constexpr T11Row kT11[] = {
    {"Cu", 168.4, 121.4, 75.4, 137.07, 54.64, 40.03, 47.34, 45.96, 49.45, 48.17},
    {"Ni", 246.5, 147.3, 124.7, 180.37, 94.66, 77.66, 86.16, 84.95, 88.10, 86.90},
    {"Al", 107.3, 60.8, 28.3, 76.30, 26.28, 26.04, 26.16, 26.16, 26.17, 26.17},
    {"IN625", 243.3, 156.7, 117.8, 185.57, 88.00, 69.78, 78.89, 77.48, 81.16, 79.78},
};

TEST(CubicBounds, TheoryT11Table) {
  for (const T11Row& r : kT11) {
    const CubicBounds b = cubic_polycrystal_bounds(r.C11, r.C12, r.C44);
    EXPECT_NEAR(b.K, r.K, 0.01) << r.name;
    EXPECT_NEAR(b.G_voigt, r.G_V, 0.01) << r.name;
    EXPECT_NEAR(b.G_reuss, r.G_R, 0.01) << r.name;
    EXPECT_NEAR(b.G_hill, r.G_H, 0.01) << r.name;
    EXPECT_NEAR(b.G_hs_lower, r.G_hs_lo, 0.01) << r.name;
    EXPECT_NEAR(b.G_hs_upper, r.G_hs_hi, 0.01) << r.name;
    EXPECT_NEAR(b.G_self_consistent, r.G_sc, 0.01) << r.name;
  }
}

// Hashin & Shtrikman (1962) closed form with beta_i = -3(K + 2G_i)/(5G_i(3K + 4G_i)) (docs/derivations.md
// §3), for A > 1 (Cu) and A < 1 (Cr, a crystal with C44 < (C11 - C12)/2).
TEST(CubicBounds, UnifiedFormulaEqualsHashinShtrikmanClosedForm) {
  for (const auto& c : {std::array<double, 3>{168.4, 121.4, 75.4}, std::array<double, 3>{350.0, 57.8, 101.0}}) {
    const double K = (c[0] + 2 * c[1]) / 3, G1 = (c[0] - c[1]) / 2, G2 = c[2];
    const double b1 = -3 * (K + 2 * G1) / (5 * G1 * (3 * K + 4 * G1));
    const double b2 = -3 * (K + 2 * G2) / (5 * G2 * (3 * K + 4 * G2));
    const double from_g1 = G1 + 3 / (5 / (G2 - G1) - 4 * b1);
    const double from_g2 = G2 + 2 / (5 / (G1 - G2) - 6 * b2);
    const double lower = G2 > G1 ? from_g1 : from_g2, upper = G2 > G1 ? from_g2 : from_g1;
    const CubicBounds b = cubic_polycrystal_bounds(c[0], c[1], c[2]);
    EXPECT_NEAR(b.G_hs_lower, lower, 1e-12 * lower);
    EXPECT_NEAR(b.G_hs_upper, upper, 1e-12 * upper);
  }
}

// Self-consistent modulus is the fixed point of the comparison-medium formula G = G_eff(G), and the
// estimates are ordered Reuss <= HS- <= SC <= HS+ <= Voigt for any stable cubic crystal.
TEST(CubicBounds, SelfConsistentFixedPointAndOrdering) {
  for (int i = 0; i < 50; ++i) {
    const double C11 = 100.0 + 7.0 * i, C12 = 20.0 + 2.3 * i * std::fabs(std::sin(i)), C44 = 5.0 + 4.1 * i;
    const CubicBounds b = cubic_polycrystal_bounds(C11, C12, C44);
    const double K = (C11 + 2 * C12) / 3, G1 = (C11 - C12) / 2, G2 = C44, G = b.G_self_consistent;
    const double gs = G * (9 * K + 8 * G) / (6 * (K + 2 * G));
    EXPECT_NEAR(5 / (2 / (G1 + gs) + 3 / (G2 + gs)) - gs, G, 1e-10 * G) << i;
    const double tol = 1e-12 * b.G_voigt;
    EXPECT_LE(b.G_reuss, b.G_hs_lower + tol) << i;
    EXPECT_LE(b.G_hs_lower, b.G_self_consistent + tol) << i;
    EXPECT_LE(b.G_self_consistent, b.G_hs_upper + tol) << i;
    EXPECT_LE(b.G_hs_upper, b.G_voigt + tol) << i;
  }
}

TEST(CubicFit, RecoversCubicConstantsAndZener) {
  const CubicFit f = fit_cubic(cubic_voigt(168.4, 121.4, 75.4));
  EXPECT_DOUBLE_EQ(f.C11, 168.4);
  EXPECT_DOUBLE_EQ(f.C12, 121.4);
  EXPECT_DOUBLE_EQ(f.C44, 75.4);
  EXPECT_NEAR(f.zener, 3.209, 5e-4);  // docs/derivations.md §3 table
  EXPECT_LT(f.residual, 1e-15);
}

// A rotated anisotropic crystal is not cubic in the sample frame; rotated back, the fit is exact again.
TEST(CubicFit, ResidualDetectsMisalignment) {
  const Mat6 C = cubic_voigt(168.4, 121.4, 75.4);
  const Mat3 R = sample_to_crystal(random_orientation(1, 3));
  const Mat6 Cs = rotate_voigt_stiffness(C, R);
  EXPECT_GT(fit_cubic(Cs).residual, 0.05);
  const CubicFit back = fit_cubic(rotate_voigt_stiffness(Cs, R.transpose()));
  EXPECT_NEAR(back.C11, 168.4, 1e-10);
  EXPECT_NEAR(back.C12, 121.4, 1e-10);
  EXPECT_NEAR(back.C44, 75.4, 1e-10);
  EXPECT_LT(back.residual, 1e-13);
}

// Isotropic C(lambda, mu): K = lambda + 2mu/3, G = mu, E = mu(3lambda + 2mu)/(lambda + mu),
// nu = lambda / (2(lambda + mu)).
TEST(IsotropicProjection, ExactForIsotropicStiffness) {
  const double lambda = 1.1e11, mu = 0.8e11;
  const Isotropic p = isotropic_projection(cubic_voigt(lambda + 2 * mu, lambda, mu));
  EXPECT_NEAR(p.K, lambda + 2 * mu / 3, 1e-12 * p.K);
  EXPECT_NEAR(p.G, mu, 1e-12 * mu);
  EXPECT_NEAR(p.E, mu * (3 * lambda + 2 * mu) / (lambda + mu), 1e-12 * p.E);
  EXPECT_NEAR(p.nu, lambda / (2 * (lambda + mu)), 1e-12);
}

// The projection uses only the rotation invariants C_iijj and C_ijij, so for a cubic crystal in any
// orientation it gives K = (C11 + 2C12)/3 and G = Voigt G.
TEST(IsotropicProjection, RotationInvariantAndEqualToVoigtForCubic) {
  const Mat6 C = cubic_voigt(243.3, 156.7, 117.8);
  for (int i = 0; i < 10; ++i) {
    const Isotropic p = isotropic_projection(rotate_voigt_stiffness(C, sample_to_crystal(random_orientation(9, i))));
    EXPECT_NEAR(p.K, 185.57, 0.01);
    EXPECT_NEAR(p.G, 88.00, 0.01);
  }
}

TEST(SymmetricAsymmetry, ZeroForSymmetricAndExactForOneEntry) {
  Mat6 C = cubic_voigt(2.0, 1.0, 1.0);
  EXPECT_EQ(symmetric_asymmetry(C), 0.0);
  const double delta = 1e-3;
  C(0, 1) += delta;
  EXPECT_NEAR(symmetric_asymmetry(C), std::sqrt(2.0) * delta / C.norm(), 1e-15);
}

TEST(CubicBounds, UnstableCrystalIsRejected) {
  EXPECT_THROW(cubic_polycrystal_bounds(100.0, 120.0, 50.0), InputError);
  EXPECT_THROW(cubic_polycrystal_bounds(100.0, 50.0, 0.0), InputError);
}

}  // namespace
}  // namespace demcp
