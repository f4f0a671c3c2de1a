// SPDX-License-Identifier: MIT
// Direction-dependent bond stiffness (docs/model.md §4) and the affine stiffness
// of docs/derivations.md eq. (1.1), checked against docs/derivations.md §8 T5/T9
// and the docs/model.md §4 table.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "demcp/crystal/affine_stiffness.hpp"
#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/crystal/direction_stiffness.hpp"
#include "demcp/crystal/fibonacci_sphere.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

const std::vector<Vec3>& isotropic_fabric() {
  static const std::vector<Vec3> n = fibonacci_sphere(400000);
  return n;
}

// Affine C of the isotropic fabric (c = N l^2 / V = 1) with kn(n) = k0 * factor(n), ks constant.
template <class Factor>
Mat6 affine_of(Factor factor, double k0, double ks) {
  const std::vector<Vec3>& n = isotropic_fabric();
  std::vector<double> kn(n.size()), kss(n.size(), ks), w(n.size(), 1.0 / static_cast<double>(n.size()));
  for (std::size_t c = 0; c < n.size(); ++c) kn[c] = k0 * factor(n[c]);
  return affine_stiffness(n, kn, kss, w);
}

// The 48 operations of the cubic point group m-3m: signed permutation matrices.
std::vector<Mat3> cubic_operations() {
  std::vector<Mat3> ops;
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 m = Mat3::Zero();
      for (int r = 0; r < 3; ++r) m(r, p[r]) = (signs >> r & 1) ? -1.0 : 1.0;
      ops.push_back(m);
    }
  return ops;
}

std::vector<SpheroidDistribution> all_variants(double a_i, double a_j) {
  std::vector<SpheroidDistribution> v;
  for (AxisSet axes : {AxisSet::u100, AxisSet::u111})
    for (SpheroidProfile p : {SpheroidProfile::lobe, SpheroidProfile::centred})
      for (Combiner c : {Combiner::max, Combiner::sum}) v.push_back({axes, p, c, a_i, a_j});
  return v;
}

TEST(SpheroidDistribution, InvariantUnderCubicSymmetryAndInversion) {
  const std::vector<Mat3> ops = cubic_operations();
  ASSERT_EQ(ops.size(), 48u);
  for (const SpheroidDistribution& d : all_variants(2.3, 1.0))
    for (int i = 0; i < 50; ++i) {
      const Vec3 n = fibonacci_point(i * 7 + 3, 357);
      const double f = spheroid_value(d, n);
      EXPECT_NEAR(spheroid_value(d, -n), f, 1e-12 * f);
      for (const Mat3& op : ops) EXPECT_NEAR(spheroid_value(d, op * n), f, 1e-12 * f);
    }
}

// Along [100] a lobe reaches 2 a_i and a centred spheroid a_i; the two other <100> spheroids give 0
// (lobe) or a_j (centred) there.
TEST(SpheroidDistribution, AnalyticRadiiAlongAxes) {
  const double ai = 2.0, aj = 0.7;
  const Vec3 x = Vec3::UnitX();
  EXPECT_DOUBLE_EQ(spheroid_value({AxisSet::u100, SpheroidProfile::lobe, Combiner::max, ai, aj}, x), 2 * ai);
  EXPECT_DOUBLE_EQ(spheroid_value({AxisSet::u100, SpheroidProfile::lobe, Combiner::sum, ai, aj}, x), 2 * ai);
  EXPECT_DOUBLE_EQ(spheroid_value({AxisSet::u100, SpheroidProfile::centred, Combiner::max, ai, aj}, x), ai);
  EXPECT_NEAR(spheroid_value({AxisSet::u100, SpheroidProfile::centred, Combiner::sum, ai, aj}, x), ai + 2 * aj, 1e-15);
  const Vec3 d111 = Vec3(1, 1, 1).normalized();
  EXPECT_NEAR(spheroid_value({AxisSet::u111, SpheroidProfile::lobe, Combiner::max, ai, aj}, d111), 2 * ai, 1e-14);
}

// For a_i = a_j = a a lobe is a sphere through the origin, rho = 2a|n.u|, whose spherical mean is a;
// the sum over 3 or 4 axes has mean 3a or 4a, a centred sphere has mean a.
TEST(SpheroidDistribution, MeanOfSpheresIsAnalytic) {
  const double a = 1.7;
  EXPECT_NEAR(spheroid_mean({AxisSet::u100, SpheroidProfile::lobe, Combiner::sum, a, a}), 3 * a, 1e-5 * 3 * a);
  EXPECT_NEAR(spheroid_mean({AxisSet::u111, SpheroidProfile::lobe, Combiner::sum, a, a}), 4 * a, 1e-5 * 4 * a);
  // A constant is exact up to the rounding of 20 000 additions.
  EXPECT_NEAR(spheroid_mean({AxisSet::u111, SpheroidProfile::centred, Combiner::max, a, a}), a,
              20000 * std::numeric_limits<double>::epsilon() * a);
}

// Normalisation: the factor has spherical mean 1 over an independent, 20x finer quadrature.
TEST(DirectionLaw, FactorsHaveUnitMean) {
  std::vector<DirectionLaw> laws{IsotropicDirection{}, make_cubic_harmonic_law(-2.5), make_cubic_harmonic_law(3.75)};
  for (const SpheroidDistribution& d : all_variants(4.0, 1.0)) laws.push_back(make_spheroid_law(d));
  const std::vector<Vec3>& n = isotropic_fabric();
  for (const DirectionLaw& law : laws) {
    double mean = 0.0;
    for (const Vec3& v : n) mean += direction_factor(law, v);
    EXPECT_NEAR(mean / static_cast<double>(n.size()), 1.0, 2e-5);
  }
}

// 1 + beta(sum n^4 - 3/5) is 1 + 2beta/5 along <100> and 1 - 4beta/15 along <111>.
TEST(DirectionLaw, CubicHarmonicValues) {
  EXPECT_NEAR(cubic_harmonic_factor(1.5, Vec3::UnitY()), 1.6, 1e-15);
  EXPECT_NEAR(cubic_harmonic_factor(1.5, Vec3(-1, 1, 1).normalized()), 0.6, 1e-15);
  EXPECT_NEAR(direction_factor(make_cubic_harmonic_law(-2.5), Vec3::UnitZ()), 0.0, 1e-15);
}

TEST(DirectionLaw, RejectsInvalidParameters) {
  EXPECT_THROW(make_cubic_harmonic_law(3.8), InputError);
  EXPECT_THROW(make_cubic_harmonic_law(-2.6), InputError);
  EXPECT_THROW(make_spheroid_law({AxisSet::u100, SpheroidProfile::lobe, Combiner::max, 0.0, 1.0}), InputError);
}

// docs/derivations.md §8 T5 / §1.5: random isotropic fabric with kn = k0 (1 + beta Q4), ks = 0:
// C11 = k0/5 + 16 k4/1575, C12 = C44 = k0/15 - 8 k4/1575, A = (105 - 8beta)/(105 + 12beta).
TEST(AffineStiffness, CubicHarmonicFabricT5) {
  const double k0 = 1.0;
  for (const auto& [beta, zener] : {std::pair{-2.5, 5.0 / 3.0}, std::pair{0.0, 1.0}, std::pair{3.75, 0.5}}) {
    const DirectionLaw law = make_cubic_harmonic_law(beta);
    const Mat6 C = affine_of([&](const Vec3& n) { return direction_factor(law, n); }, k0, 0.0);
    const CubicFit f = fit_cubic(C);
    EXPECT_NEAR(f.zener, zener, 1e-3) << beta;
    EXPECT_NEAR(f.C12, f.C44, 1e-12 * f.C11) << beta;
    EXPECT_NEAR(f.C11, k0 / 5 + 16 * beta * k0 / 1575, 1e-4 * k0) << beta;
    EXPECT_NEAR(f.C12, k0 / 15 - 8 * beta * k0 / 1575, 1e-4 * k0) << beta;
    EXPECT_LT(symmetric_asymmetry(C), 1e-14);
  }
}

// docs/derivations.md §8 T9: isotropic fabric, c = 1, kn = 1, alpha = ks/kn: E and nu of the affine estimate.
TEST(AffineStiffness, IsotropicFabricT9) {
  struct Row {
    double alpha, E, nu;
  };
  for (const Row& r : {Row{0.0, 1.0 / 6.0, 0.25}, Row{0.25, 0.2157, 0.1765}, Row{0.5, 0.2593, 0.1111},
                       Row{1.0, 1.0 / 3.0, 0.0}}) {
    const Isotropic p = isotropic_projection(affine_of([](const Vec3&) { return 1.0; }, 1.0, r.alpha));
    EXPECT_NEAR(p.E, r.E, 1e-4) << r.alpha;
    EXPECT_NEAR(p.nu, r.nu, 1e-4) << r.alpha;
    EXPECT_NEAR(p.K, 1.0 / 9.0, 1e-6) << r.alpha;
  }
}

// docs/model.md §4 table (normal stiffness from the spheroid law with mean 1, shear isotropic with
// ks = kappa <kn>), quoted to 3 digits: C12/C11, C44/C11 and Z.
TEST(AffineStiffness, SpheroidLawsPaperNotesTable) {
  struct Row {
    AxisSet axes;
    SpheroidProfile profile;
    double eta, kappa, c12_c11, c44_c11, zener;
  };
  const Row rows[] = {
      {AxisSet::u100, SpheroidProfile::lobe, 2, 0.0, 0.245, 0.245, 0.65},
      {AxisSet::u100, SpheroidProfile::lobe, 2, 0.3, 0.132, 0.322, 0.74},
      {AxisSet::u100, SpheroidProfile::lobe, 4, 0.0, 0.181, 0.181, 0.44},
      {AxisSet::u111, SpheroidProfile::lobe, 2, 0.0, 0.418, 0.418, 1.44},
      {AxisSet::u111, SpheroidProfile::lobe, 4, 0.0, 0.499, 0.499, 1.99},
      {AxisSet::u111, SpheroidProfile::lobe, 4, 0.3, 0.306, 0.547, 1.58},
      {AxisSet::u100, SpheroidProfile::centred, 4, 0.0, 0.265, 0.265, 0.72},
      {AxisSet::u111, SpheroidProfile::centred, 4, 0.0, 0.399, 0.399, 1.33},
  };
  for (const Row& r : rows) {
    const DirectionLaw law = make_spheroid_law({r.axes, r.profile, Combiner::max, r.eta, 1.0});
    const CubicFit f = fit_cubic(affine_of([&](const Vec3& n) { return direction_factor(law, n); }, 1.0, r.kappa));
    EXPECT_NEAR(f.C12 / f.C11, r.c12_c11, 0.01) << r.eta << " " << r.kappa;
    EXPECT_NEAR(f.C44 / f.C11, r.c44_c11, 0.01) << r.eta << " " << r.kappa;
    EXPECT_NEAR(f.zener, r.zener, 0.01) << r.eta << " " << r.kappa;
    // docs/derivations.md §1.4: C12 - C44 = -<ks>/6 for any cubic-symmetric fabric (here c = 1).
    EXPECT_NEAR(f.C12 - f.C44, -r.kappa / 6.0, 1e-4);
  }
}

// docs/derivations.md §8 T1: a lattice is exact in the affine sum. FCC NN, kn = 1, ks = 0.3, a = 1:
// per-atom volume 1/4, 12 neighbours counted once (6 bonds), l^2 = 1/2: C = (2.6, 0.7, 1.3).
TEST(AffineStiffness, FccLatticeT1) {
  std::vector<Vec3> n;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      for (double s : {1.0, -1.0}) {
        Vec3 v = Vec3::Zero();
        v[i] = 1.0;
        v[j] = s;
        n.push_back(v.normalized());
      }
  const std::vector<double> kn(n.size(), 1.0), ks(n.size(), 0.3), w(n.size(), 0.5 / 0.25);
  const CubicFit f = fit_cubic(affine_stiffness(n, kn, ks, w));
  EXPECT_NEAR(f.C11, 2.6, 1e-12);
  EXPECT_NEAR(f.C12, 0.7, 1e-12);
  EXPECT_NEAR(f.C44, 1.3, 1e-12);
  EXPECT_LT(f.residual, 1e-14);
}

}  // namespace
}  // namespace demcp
