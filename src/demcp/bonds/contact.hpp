// SPDX-License-Identifier: MIT
// Compression-only contact between unbonded touching elements (docs/model.md §3): off in the paper's cases;
// when on, it keeps failed regions from interpenetrating. A linear spring on the overlap, with the
// stiffness of a parallel bond of full radius, k = modulus π min(Ri,Rj)² / (Ri + Rj); no tension, no shear.
#pragma once
#include <cmath>

#include "demcp/core/math.hpp"

namespace demcp {

inline double contact_stiffness(double modulus, double radius_i, double radius_j) {
  const double r = std::min(radius_i, radius_j);
  return modulus * M_PI * r * r / (radius_i + radius_j);
}

// Force on j from i for branch x_j - x_i: repulsive along the branch when the spheres overlap, else 0.
inline Vec3 contact_force(double stiffness, const Vec3& branch, double radius_i, double radius_j) {
  const double l = branch.norm();
  const double overlap = radius_i + radius_j - l;
  if (overlap <= 0 || l == 0) return Vec3::Zero();
  return (stiffness * overlap / l) * branch;
}

}  // namespace demcp
