// SPDX-License-Identifier: MIT
// Small fixed-size linear algebra used everywhere: Eigen's 3-vectors, 3x3 and 6x6 matrices.
#pragma once
#include <Eigen/Dense>

namespace demcp {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Quat = Eigen::Quaterniond;
}  // namespace demcp
