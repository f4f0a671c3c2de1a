// SPDX-License-Identifier: MIT
// PFC local damping (docs/model.md §6), one degree of freedom at a time: the law the step applies to
// the resultants before its second half kick.
#pragma once
#include <cmath>

#include "demcp/core/math.hpp"

namespace demcp {

// Local (non-viscous) damping F_d = -α |F| sign(v) per component, plus optional viscous damping -c v
// (c as a fraction of the critical value is applied by the caller through viscous_rate = c/m).
inline Vec3 damped_force(const Vec3& f, const Vec3& v, double alpha) {
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    // sign(v) without a branch: the sign of a velocity component is a coin toss for the predictor.
    const double s = static_cast<double>(v[k] > 0) - static_cast<double>(v[k] < 0);
    out[k] = f[k] - alpha * std::abs(f[k]) * s;
  }
  return out;
}

}  // namespace demcp
