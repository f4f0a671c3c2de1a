// SPDX-License-Identifier: MIT
// Nelder–Mead finds the analytic minimum of smooth functions: a strictly convex quadratic (where
// the method is known to converge in two dimensions, Lagarias et al., SIAM J. Optim. 9 (1998) 112),
// the same in three dimensions, and Rosenbrock's valley (minimum at (1, 1)).
#include <gtest/gtest.h>

#include <cmath>

#include "demcp/analysis/nelder_mead.hpp"

using demcp::nelder_mead;

TEST(NelderMead, FindsTheMinimumOfAQuadraticIn2D) {
  const Eigen::Vector2d centre(0.3, -1.7);
  int calls = 0;
  const auto f = [&](const Eigen::Vector2d& x) {
    ++calls;
    const Eigen::Vector2d d = x - centre;
    return d[0] * d[0] + 10 * d[1] * d[1] + 3 * d[0] * d[1];  // positive definite (det 31/4 > 0)
  };
  const Eigen::Vector2d x = nelder_mead<2>(f, Eigen::Vector2d(2, 2), 0.5, 200);
  EXPECT_LT((x - centre).norm(), 1e-8);
  // Three vertices, then per iteration two evaluations, or 2 + N on a shrink.
  EXPECT_LE(calls, 3 + 200 * 4);
}

TEST(NelderMead, FindsTheMinimumOfAQuadraticIn3D) {
  const Eigen::Vector3d centre(1.0, -2.0, 0.5), weight(1, 4, 9);
  const auto f = [&](const Eigen::Vector3d& x) { return (x - centre).cwiseAbs2().dot(weight); };
  const Eigen::Vector3d x = nelder_mead<3>(f, Eigen::Vector3d::Zero(), 0.5, 400);
  EXPECT_LT((x - centre).norm(), 1e-8);
}

TEST(NelderMead, FollowsRosenbrocksValley) {
  const auto f = [](const Eigen::Vector2d& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  const Eigen::Vector2d x = nelder_mead<2>(f, Eigen::Vector2d(-1.2, 1.0), 0.1, 400);
  EXPECT_LT((x - Eigen::Vector2d(1, 1)).norm(), 1e-6);
}
