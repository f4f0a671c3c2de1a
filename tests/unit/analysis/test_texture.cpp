// SPDX-License-Identifier: MIT
// Texture of cubic crystals (docs/texture.md): the m-3m reduction to the standard triangle, fibre
// fractions against the exact solid angles of their cones, the equal-area projection, the kernel's
// normalisation and half-width, and pole and inverse pole figures against brute-force sums, single
// orientations and uniformly random sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "demcp/analysis/texture.hpp"
#include "demcp/crystal/fibonacci_sphere.hpp"
#include "demcp/crystal/orientation.hpp"

namespace demcp::texture {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPi = std::numbers::pi;

std::vector<Mat3> random_orientations(int n, std::uint64_t seed) {
  std::vector<Mat3> g;
  for (int i = 0; i < n; ++i) g.push_back(sample_to_crystal(random_orientation(seed, static_cast<std::uint64_t>(i))));
  return g;
}

// The sample z axis in each crystal's frame.
std::vector<Vec3> crystal_axes(const std::vector<Mat3>& g) {
  std::vector<Vec3> a;
  for (const Mat3& m : g) a.push_back(m * Vec3::UnitZ());
  return a;
}

bool in_triangle(const Vec3& r) { return 0 <= r.y() && r.y() <= r.x() && r.x() <= r.z(); }

std::size_t cell_of(const DensityGrid& g, const Vec2& p) {
  const double cell = (g.x1 - g.x0) / g.nx;
  const int i = static_cast<int>(std::floor((p.x() - g.x0) / cell));
  const int j = static_cast<int>(std::floor((p.y() - g.y0) / cell));
  return static_cast<std::size_t>(j * g.nx + i);
}

TEST(Texture, CubicRotationsAreTheGroup432) {
  const auto& R = cubic_rotations();
  for (std::size_t a = 0; a < R.size(); ++a) {
    EXPECT_NEAR((R[a] * R[a].transpose() - Mat3::Identity()).norm(), 0.0, 0.0);
    EXPECT_EQ(R[a].determinant(), 1.0);
    for (std::size_t b = 0; b < a; ++b) EXPECT_GT((R[a] - R[b]).norm(), 1.0) << "rotations " << a << " and " << b;
    // Closed under products: every product is one of the 24.
    for (const Mat3& Rb : R) {
      const Mat3 p = R[a] * Rb;
      EXPECT_TRUE(std::any_of(R.begin(), R.end(), [&](const Mat3& r) { return (r - p).norm() == 0.0; }));
    }
  }
}

TEST(Texture, ReductionLandsInTheTriangleAndIsInvariantUnderM3m) {
  const auto& R = cubic_rotations();
  for (const Vec3& d : crystal_axes(random_orientations(500, 3))) {
    const Vec3 r = reduce_to_standard_triangle(d);
    EXPECT_TRUE(in_triangle(r)) << r.transpose();
    EXPECT_NEAR(r.norm(), d.norm(), 1e-15);
    // r is an m-3m image of d ...
    EXPECT_TRUE(std::any_of(R.begin(), R.end(), [&](const Mat3& m) {
      return (m * d - r).norm() < 1e-15 || (m * d + r).norm() < 1e-15;
    }));
    // ... and every image of d reduces to it.
    for (const Mat3& m : R) {
      EXPECT_EQ(reduce_to_standard_triangle(m * d), r);
      EXPECT_EQ(reduce_to_standard_triangle(-(m * d)), r);
    }
  }
}

TEST(Texture, AngleToFamilyIsTheNearestDirection) {
  for (const Vec3& d : crystal_axes(random_orientations(300, 5)))
    for (Family f : kFamilies) {
      double best = kPi;
      for (const Vec3& c : family_directions(f)) best = std::min(best, std::acos(std::min(1.0, std::abs(c.dot(d)))));
      EXPECT_NEAR(angle_to_family(d, f), best, 1e-7);
    }
  EXPECT_NEAR(angle_to_family(Vec3(0, 0, 1), Family::d100), 0.0, 1e-12);
  EXPECT_NEAR(angle_to_family(Vec3(0, 0, 1), Family::d111), std::acos(1 / std::sqrt(3.0)), 1e-12);
  EXPECT_NEAR(angle_to_family(Vec3(1, -1, 1).normalized(), Family::d111), 0.0, 1e-7);
}

// 6, 12 and 8 cones of half-angle 15 deg cover 3, 6 and 4 times (1 - cos 15 deg) of the sphere:
// checked on a 400 000-point Fibonacci quadrature (its error ~ 1/n).
TEST(Texture, RandomFamilyFractionsAreTheConesSolidAngles) {
  const std::vector<Vec3> sphere = fibonacci_sphere(400000);
  const std::array<double, 3> measured = fibre_fractions(sphere, 15 * kDeg);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(measured[k], random_family_fraction(kFamilies[k], 15 * kDeg), 2e-5);
  EXPECT_NEAR(random_family_fraction(Family::d100, 15 * kDeg), 3 * (1 - std::cos(15 * kDeg)), 1e-15);
  EXPECT_NEAR(random_family_fraction(Family::d100, 15 * kDeg), 0.102222, 1e-6);
  EXPECT_NEAR(random_family_fraction(Family::d110, 15 * kDeg), 0.204445, 1e-6);
  EXPECT_NEAR(random_family_fraction(Family::d111, 15 * kDeg), 0.136297, 1e-6);
  EXPECT_THROW(random_family_fraction(Family::d110, 31 * kDeg), std::invalid_argument);
}

// Uniformly random orientations put the tensile axis uniformly on the sphere: each fibre fraction is a
// binomial proportion around its cone's solid-angle fraction.
TEST(Texture, RandomOrientationsGiveTheSolidAngleFractionsWithin3Sigma) {
  const int n = 20000;
  const std::array<double, 3> f = fibre_fractions(crystal_axes(random_orientations(n, 11)), 15 * kDeg);
  for (std::size_t k = 0; k < 3; ++k) {
    const double p = random_family_fraction(kFamilies[k], 15 * kDeg);
    EXPECT_NEAR(f[k], p, 3 * std::sqrt(p * (1 - p) / n)) << family_name(kFamilies[k]);
  }
}

TEST(Texture, FibreFractionsOfSingleOrientations) {
  const std::array<double, 3> cube = fibre_fractions({Vec3(0, 0, 1), Vec3(0, 1, 0.1).normalized()}, 15 * kDeg);
  EXPECT_EQ(cube[0], 1.0);
  EXPECT_EQ(cube[1], 0.0);
  EXPECT_EQ(cube[2], 0.0);
  const std::array<double, 3> f111 = fibre_fractions({Vec3(1, 1, -1).normalized()}, 15 * kDeg);
  EXPECT_EQ(f111[2], 1.0);
  EXPECT_EQ(f111[0] + f111[1], 0.0);
  EXPECT_THROW(fibre_fractions({}, 15 * kDeg), std::invalid_argument);
}

TEST(Texture, EqualAreaProjectionKeepsAreas) {
  for (const Vec3& u : fibonacci_sphere(200)) {
    if (u.z() < 0) continue;
    EXPECT_NEAR((equal_area_inverse(equal_area(u)) - u).norm(), 0.0, 1e-14);
  }
  EXPECT_NEAR(equal_area(Vec3(0.6, 0.8, 0)).norm(), 1.0, 1e-15);
  EXPECT_NEAR(equal_area(Vec3(0, 0, 1)).norm(), 0.0, 0.0);
  // A rectangle of the disc holds the share area / pi of uniform directions of the upper hemisphere.
  const std::vector<Vec3> sphere = fibonacci_sphere(400000);
  std::size_t upper = 0, in = 0;
  for (const Vec3& u : sphere) {
    if (u.z() < 0) continue;
    ++upper;
    const Vec2 p = equal_area(u);
    if (p.x() > 0.1 && p.x() < 0.6 && p.y() > -0.3 && p.y() < 0.5) ++in;
  }
  EXPECT_NEAR(static_cast<double>(in) / static_cast<double>(upper), 0.5 * 0.8 / kPi, 1e-4);
}

TEST(Texture, KernelHasUnitMassAndItsHalfWidth) {
  for (double h : {2 * kDeg, 5 * kDeg, 20 * kDeg}) {
    const double kappa = kernel_kappa(h);
    EXPECT_NEAR(kernel_density(kappa, std::cos(h)) / kernel_density(kappa, 1.0), 0.5, 1e-12);
    // Integral over the sphere: 2 pi times the integral over cos(angle), by Simpson's rule.
    const int m = 200000;
    double sum = 0;
    for (int i = 0; i <= m; ++i) {
      const double c = -1.0 + 2.0 * i / m;
      sum += (i == 0 || i == m ? 1 : i % 2 ? 4 : 2) * kernel_density(kappa, c);
    }
    EXPECT_NEAR(2 * kPi * sum * (2.0 / m) / 3, 1.0, 1e-6) << "h " << h / kDeg;
  }
  EXPECT_NEAR(kernel_kappa(5 * kDeg), 182.2, 0.05);
}

// The windowed sums against every kernel of every pole at every cell: the cut-off drops less than
// 2 kappa e^-15 (both ends of every pole beyond it) and nothing else.
TEST(Texture, DensitiesEqualTheBruteForceSums) {
  const std::vector<Mat3> g = random_orientations(40, 17);
  const double h = 5 * kDeg, kappa = kernel_kappa(h), tolerance = 2 * kappa * std::exp(-15.0);
  const Mat3 basis = Mat3::Identity();
  for (Family f : kFamilies) {
    const DensityGrid pf = pole_figure(g, f, basis, h, 41);
    const std::vector<Vec3>& family = family_directions(f);
    int inside = 0;
    for (int j = 0; j < pf.ny; ++j)
      for (int i = 0; i < pf.nx; ++i) {
        const double v = pf.mrd[static_cast<std::size_t>(j * pf.nx + i)];
        const Vec2 p = pf.centre(i, j);
        ASSERT_EQ(std::isnan(v), p.squaredNorm() > 1.0);
        if (std::isnan(v)) continue;
        ++inside;
        const Vec3 u = equal_area_inverse(p);
        double sum = 0;
        for (const Mat3& m : g)
          for (const Vec3& c : family) {
            const double cosine = u.dot(m.transpose() * c);
            sum += 0.5 * (kernel_density(kappa, cosine) + kernel_density(kappa, -cosine));
          }
        EXPECT_NEAR(v, 4 * kPi * sum / static_cast<double>(g.size() * family.size()), tolerance);
      }
    EXPECT_GT(inside, 1200);
  }
  const std::vector<Vec3> axes = crystal_axes(g);
  const DensityGrid ipf = inverse_pole_figure(axes, h, 30);
  int inside = 0;
  for (int j = 0; j < ipf.ny; ++j)
    for (int i = 0; i < ipf.nx; ++i) {
      const double v = ipf.mrd[static_cast<std::size_t>(j * ipf.nx + i)];
      const Vec2 p = ipf.centre(i, j);
      const Vec3 u = equal_area_inverse(p);
      ASSERT_EQ(std::isnan(v), p.squaredNorm() > 1.0 || !in_triangle(u));
      if (std::isnan(v)) continue;
      ++inside;
      double sum = 0;
      for (const Vec3& a : axes)
        for (const Mat3& r : cubic_rotations()) {
          const double cosine = u.dot(r * a);
          sum += kernel_density(kappa, cosine) + kernel_density(kappa, -cosine);
        }
      EXPECT_NEAR(v, 4 * kPi * sum / (48.0 * static_cast<double>(axes.size())), tolerance);
    }
  EXPECT_GT(inside, 300);
}

// One crystal: the poles where its orientation matrix puts them, and the peak density there,
// 4 pi / size * K(0) / 2 = kappa / (size (1 - e^-2kappa)) at a pole's own cell centre.
TEST(Texture, ASingleOrientationGivesItsPoles) {
  const double phi1 = 30 * kDeg;
  const Mat3 g = sample_to_crystal(quat_from_bunge(phi1, 0, 0));
  const Mat3 basis = Mat3::Identity();
  const std::vector<Vec3> p100 = sample_poles(g, Family::d100, basis);
  EXPECT_NEAR((p100[0] - Vec3(std::cos(phi1), std::sin(phi1), 0)).norm(), 0.0, 1e-15);  // [100] at azimuth phi1
  EXPECT_NEAR((p100[2] - Vec3::UnitZ()).norm(), 0.0, 1e-15);                           // [001] at the centre
  const double h = 5 * kDeg, kappa = kernel_kappa(h);
  const DensityGrid pf100 = pole_figure({g}, Family::d100, basis, h, 101);
  const std::size_t centre = cell_of(pf100, Vec2(0, 0));
  EXPECT_NEAR(pf100.mrd[centre], 4 * kPi / 3 * 0.5 * kernel_density(kappa, 1.0), 1e-9);
  EXPECT_EQ(pf100.max(), pf100.mrd[centre]);
  // The {111} poles of a general orientation: each pole's cell is within a cell's half-diagonal
  // (at most 2.3 deg, kernel >= 0.7 of its peak) and holds most of the peak; away from them nothing.
  const Mat3 g2 = sample_to_crystal(quat_from_bunge(40 * kDeg, 35 * kDeg, 70 * kDeg));
  const DensityGrid pf111 = pole_figure({g2}, Family::d111, basis, h, 101);
  const double peak = 4 * kPi / 4 * 0.5 * kernel_density(kappa, 1.0);
  for (const Vec3& s : sample_poles(g2, Family::d111, basis)) {
    // A pole right on the rim shows half of itself on each side; take the cell inside.
    const Vec2 p = equal_area(s) * (1 - 1e-3);
    EXPECT_GT(pf111.mrd[cell_of(pf111, p)], 0.7 * peak) << s.transpose();
    EXPECT_LT(pf111.mrd[cell_of(pf111, p)], 1.0001 * peak);
  }
  EXPECT_NEAR(pf111.mrd[cell_of(pf111, -equal_area(sample_poles(g2, Family::d111, basis)[0]) * 0.5)], 0.0, 1e-6);
  // Its tensile axis, [001] of a cube orientation, in the [001] corner of the inverse pole figure.
  const DensityGrid ipf = inverse_pole_figure({g * Vec3::UnitZ()}, h, 60);
  EXPECT_EQ(ipf.max(), ipf.mrd[0]);
  EXPECT_GT(ipf.mrd[0], 0.5 * kappa / 3);
}

// Uniformly random orientations: the mean density is 1 m.r.d. (the kernels' total mass is exact, so
// only the cells' quadrature of it differs), and the pole figures' scatter is the kernel estimate's:
// variance kappa / (2 poles) for axial poles (measured 7 %, 6 % and 3 % below it for {100}, {110} and
// {111}: a crystal's poles are not independent).
TEST(Texture, RandomOrientationsGiveOneMrdOnAverage) {
  const int n = 2000;
  const std::vector<Mat3> g = random_orientations(n, 23);
  const double h = 5 * kDeg, kappa = kernel_kappa(h);
  for (Family f : kFamilies) {
    const DensityGrid pf = pole_figure(g, f, Mat3::Identity(), h, 101);
    EXPECT_NEAR(pf.mean(), 1.0, 0.01) << family_name(f);
    double var = 0;
    int cells = 0;
    for (double v : pf.mrd)
      if (!std::isnan(v)) {
        var += (v - 1) * (v - 1);
        ++cells;
      }
    const double expected = std::sqrt(kappa / (2.0 * n * static_cast<double>(family_directions(f).size())));
    EXPECT_NEAR(std::sqrt(var / cells), expected, 0.15 * expected) << family_name(f);
  }
  const DensityGrid ipf = inverse_pole_figure(crystal_axes(g), h, 101);
  EXPECT_NEAR(ipf.mean(), 1.0, 0.02);
}

TEST(Texture, BadArgumentsThrow) {
  EXPECT_THROW(pole_figure({}, Family::d100, Mat3::Identity(), 5 * kDeg, 101), std::invalid_argument);
  EXPECT_THROW(pole_figure({Mat3::Identity()}, Family::d100, Mat3::Identity(), 5 * kDeg, 1), std::invalid_argument);
  EXPECT_THROW(inverse_pole_figure({}, 5 * kDeg, 101), std::invalid_argument);
  EXPECT_THROW(kernel_kappa(0), std::invalid_argument);
}

}  // namespace
}  // namespace demcp::texture
