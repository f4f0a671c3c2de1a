// SPDX-License-Identifier: MIT
// Affine (Voigt / Cauchy-Born) stiffness of a set of pair bonds, docs/derivations.md eq. (1.1): the exact C
// of a Bravais lattice and the unrelaxed upper estimate of a random packing. Used to fit direction laws.
#pragma once
#include <span>

#include "demcp/core/math.hpp"

namespace demcp {

// C_ijkl = sum_c w_c [ (kn_c - ks_c) n_i n_j n_k n_l
//                      + (ks_c/4)(d_ik n_j n_l + d_il n_j n_k + d_jk n_i n_l + d_jl n_i n_k) ]
// in Voigt form (11,22,33,23,13,12, engineering shear). n: unit bond directions; kn, ks: bond force
// stiffnesses [N/m]; weights: l_c^2 / V [1/m], so that C is in Pa. All spans have the same length.
Mat6 affine_stiffness(std::span<const Vec3> directions, std::span<const double> kn, std::span<const double> ks,
                      std::span<const double> weights);

}  // namespace demcp
