// SPDX-License-Identifier: MIT
#include "demcp/crystal/fibonacci_sphere.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demcp {

Vec3 fibonacci_point(int i, int n) {
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * i + 1.0) / n;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = golden_angle * i;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

std::vector<Vec3> fibonacci_sphere(int n) {
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) points.push_back(fibonacci_point(i, n));
  return points;
}

}  // namespace demcp
