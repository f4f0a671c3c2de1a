// SPDX-License-Identifier: MIT
// Voigt ↔ tensor for symmetric 3×3 strain and stress, in the order of INTERFACE.md
// (11, 22, 33, 23, 13, 12) with engineering shear: the strain vector carries 2E23, 2E13, 2E12 and
// the stress vector S23, S13, S12. With this pair, S_ij = C_ijkl E_kl reads s = C e for the 6×6
// Voigt stiffness C, and E:C:E = eᵀ C e. Rotating stiffnesses is crystal/'s job.
#pragma once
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

}  // namespace demcp
