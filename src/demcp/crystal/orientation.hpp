// SPDX-License-Identifier: MIT
// Crystal orientations in the DAMASK / Rowenhorst et al. (MSMSE 23, 083501, 2015) convention
// (Rowenhorst et al. 2015, docs/model.md §2.3): right-handed frames, passive rotations, Bunge ZXZ Euler
// angles, quaternion stored (w, x, y, z) with w >= 0, P = -1. Angles are in radians.
#pragma once
#include <cstdint>

#include "demcp/core/math.hpp"

namespace demcp {

// Quaternion of Bunge angles (phi1, Phi, phi2); normalised, w >= 0.
Quat quat_from_bunge(double phi1, double Phi, double phi2);

// Bunge angles (phi1, Phi, phi2) in [0,2pi] x [0,pi] x [0,2pi] of a unit quaternion (DAMASK qu2eu);
// at Phi = 0 only phi1 + phi2 is defined and phi2 = 0 is returned, at Phi = pi phi1 - phi2 and phi2 = 0.
Vec3 bunge_from_quat(const Quat& q);

// Passive orientation matrix g (DAMASK as_matrix, Rowenhorst eu2om): crystal-frame vector = g * sample-frame vector.
Mat3 sample_to_crystal(const Quat& q);

// Uniformly distributed orientation on SO(3) (Shoemake 1992), a pure function of (seed, index):
// the same grain gets the same orientation whatever the call order or the thread count.
Quat random_orientation(std::uint64_t seed, std::uint64_t index);

// Stiffness in Voigt form (order 11,22,33,23,13,12, engineering shear strains: sigma = C e, C44 = s23/g23)
// rotated as a 4th-order tensor: C'_ijkl = R_ia R_jb R_kc R_ld C_abcd. A crystal-frame C goes to the
// sample frame with R = g^T.
Mat6 rotate_voigt_stiffness(const Mat6& C, const Mat3& R);

// Cubic stiffness in Voigt form from its three constants.
Mat6 cubic_voigt(double C11, double C12, double C44);

}  // namespace demcp
