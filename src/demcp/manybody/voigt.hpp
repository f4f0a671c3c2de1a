// SPDX-License-Identifier: MIT
// Voigt ↔ tensor for symmetric 3×3 strain and stress, in the order of stiffness.json
// (11, 22, 33, 23, 13, 12) with engineering shear: the strain vector carries 2E23, 2E13, 2E12 and
// the stress vector S23, S13, S12. With this pair, S_ij = C_ijkl E_kl reads s = C e for the 6×6
// Voigt stiffness C, and E:C:E = eᵀ C e. Rotating stiffnesses is crystal/'s job.
#pragma once
#include <cmath>

#include "demcp/core/math.hpp"

namespace demcp {

inline Vec6 strain_to_voigt(const Mat3& E) {
  Vec6 e;
  e << E(0, 0), E(1, 1), E(2, 2), E(1, 2) + E(2, 1), E(0, 2) + E(2, 0), E(0, 1) + E(1, 0);
  return e;
}

inline Mat3 stress_from_voigt(const Vec6& s) {
  Mat3 S;
  S << s(0), s(5), s(4),
       s(5), s(1), s(3),
       s(4), s(3), s(2);
  return S;
}

// The Mandel form W C W, W = diag(1, 1, 1, √2, √2, √2), of a Voigt stiffness: its eigenvalues are those
// of C as a map of symmetric strain tensors (Born stability: all positive).
inline Mat6 mandel_form(const Mat6& C) {
  Mat6 M = 0.5 * (C + C.transpose());
  M.topRightCorner<3, 3>() *= std::sqrt(2.0);
  M.bottomLeftCorner<3, 3>() *= std::sqrt(2.0);
  M.bottomRightCorner<3, 3>() *= 2.0;
  return M;
}

}  // namespace demcp
