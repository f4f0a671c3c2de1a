// SPDX-License-Identifier: MIT
// Reading a measured 6x6 stiffness (Voigt, engineering shear) as a cubic crystal or an isotropic
// polycrystal, and the homogenization bounds a random cubic polycrystal must fall
// in (docs/derivations.md §3, §4).
#pragma once
#include "demcp/core/math.hpp"

namespace demcp {

// Cubic fit in the crystal frame (docs/derivations.md §4 step 7): C11, C12, C44 are the means of the three
// diagonal, off-diagonal (of the symmetric part) and shear entries; zener = 2 C44 / (C11 - C12);
// residual = ||C - C_cubic||_F / ||C||_F.
struct CubicFit {
  double C11, C12, C44, zener, residual;
};
CubicFit fit_cubic(const Mat6& C);

// Isotropic projection (docs/derivations.md §4 step 7): bulk K, shear G, and E =
// 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)).
struct Isotropic {
  double K, G, E, nu;
};
Isotropic isotropic_projection(const Mat6& C);

// Shear-modulus estimates of an untextured cubic polycrystal (docs/derivations.md §3, §8 T11): Voigt, Reuss,
// Hill, Hashin-Shtrikman lower/upper, self-consistent (Hershey-Kroener); K = (C11 + 2 C12)/3 is exact.
struct CubicBounds {
  double K, G_voigt, G_reuss, G_hill, G_hs_lower, G_hs_upper, G_self_consistent;
};
CubicBounds cubic_polycrystal_bounds(double C11, double C12, double C44);

// ||C - C^T||_F / ||C||_F: zero for any energy-based model (docs/derivations.md §4 step 6).
double symmetric_asymmetry(const Mat6& C);

}  // namespace demcp
