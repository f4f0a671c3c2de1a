// SPDX-License-Identifier: MIT
// Deterministic, nearly uniform unit directions (golden-angle spiral): an equal-weight quadrature for
// spherical averages, used for direction-law normalisers and isotropic-fabric reference sums.
#pragma once
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

// Point i (0 <= i < n) of the n-point spiral: z = 1 - (2i+1)/n, azimuth i * pi(3 - sqrt 5).
Vec3 fibonacci_point(int i, int n);

// All n points, each of weight 1/n on the unit sphere.
std::vector<Vec3> fibonacci_sphere(int n);

}  // namespace demcp
