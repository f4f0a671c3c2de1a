// SPDX-License-Identifier: MIT
#include "demcp/crystal/direction_stiffness.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "demcp/crystal/fibonacci_sphere.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

constexpr double kInvSqrt3 = 0.57735026918962576451;
const std::array<Vec3, 3> kAxes100{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
const std::array<Vec3, 4> kAxes111{Vec3(kInvSqrt3, kInvSqrt3, kInvSqrt3), Vec3(-kInvSqrt3, kInvSqrt3, kInvSqrt3),
                                   Vec3(kInvSqrt3, -kInvSqrt3, kInvSqrt3), Vec3(kInvSqrt3, kInvSqrt3, -kInvSqrt3)};

// Radius along n of one spheroid on axis u, with c = |n.u| (so +-u give the same value) and
// s^2 = 1 - c^2 (docs/model.md §4):
//   lobe    rho = 2 a_i a_j^2 c / (a_j^2 c^2 + a_i^2 s^2)   (ray from the origin to the far surface of a
//                                                          spheroid centred at a_i u)
//   centred rho = a_i a_j / sqrt(a_j^2 c^2 + a_i^2 s^2)
double spheroid_radius(const SpheroidDistribution& d, double c) {
  const double s2 = std::max(0.0, 1.0 - c * c);
  const double ai2 = d.a_i * d.a_i, aj2 = d.a_j * d.a_j;
  const double den = aj2 * c * c + ai2 * s2;
  return d.profile == SpheroidProfile::lobe ? 2.0 * d.a_i * aj2 * c / den : d.a_i * d.a_j / std::sqrt(den);
}

template <std::size_t N>
double combine(const SpheroidDistribution& d, const std::array<Vec3, N>& axes, const Vec3& n) {
  double acc = 0.0;
  for (const Vec3& u : axes) {
    const double rho = spheroid_radius(d, std::abs(n.dot(u)));
    acc = d.combine == Combiner::max ? std::max(acc, rho) : acc + rho;
  }
  return acc;
}

struct FactorVisitor {
  const Vec3& n;
  double operator()(const IsotropicDirection&) const { return 1.0; }
  double operator()(const SpheroidDirection& s) const { return spheroid_value(s.distribution, n) * s.inverse_mean; }
  double operator()(const CubicHarmonicDirection& c) const { return cubic_harmonic_factor(c.beta, n); }
};

}  // namespace

double spheroid_value(const SpheroidDistribution& d, const Vec3& n_crystal) {
  return d.axes == AxisSet::u100 ? combine(d, kAxes100, n_crystal) : combine(d, kAxes111, n_crystal);
}

// 20 000 equal-weight points average these kinked envelopes to ~1e-5 relative or better.
double spheroid_mean(const SpheroidDistribution& d) {
  constexpr int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += spheroid_value(d, fibonacci_point(i, n));
  return sum / n;
}

double cubic_harmonic_factor(double beta, const Vec3& n) {
  const Vec3 n2 = n.cwiseProduct(n);
  return 1.0 + beta * (n2.squaredNorm() - 0.6);
}

DirectionLaw make_spheroid_law(const SpheroidDistribution& d) {
  if (!(d.a_i > 0.0 && d.a_j > 0.0))
    throw InputError(
        fmt::format("spheroid direction law: semi-axes must be positive (a_i = {}, a_j = {})", d.a_i, d.a_j));
  return SpheroidDirection{d, 1.0 / spheroid_mean(d)};
}

// n1^4 + n2^4 + n3^4 ranges over [1/3, 1], so the factor stays >= 0 iff -5/2 <= beta <= 15/4
// (docs/derivations.md §1.5).
DirectionLaw make_cubic_harmonic_law(double beta) {
  if (!(beta >= -2.5 && beta <= 3.75))
    throw InputError(fmt::format(
        "cubic-harmonic direction law: beta = {} gives negative stiffness; need -2.5 <= beta <= 3.75", beta));
  return CubicHarmonicDirection{beta};
}

double direction_factor(const DirectionLaw& law, const Vec3& n_crystal) {
  return std::visit(FactorVisitor{n_crystal}, law);
}

}  // namespace demcp
