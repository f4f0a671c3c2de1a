// SPDX-License-Identifier: MIT
#include "demcp/crystal/cubic_fit.hpp"

#include <algorithm>
#include <cmath>

#include "demcp/crystal/orientation.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

CubicFit fit_cubic(const Mat6& C) {
  const double c11 = (C(0, 0) + C(1, 1) + C(2, 2)) / 3.0;
  const double c12 = (C(0, 1) + C(1, 0) + C(0, 2) + C(2, 0) + C(1, 2) + C(2, 1)) / 6.0;
  const double c44 = (C(3, 3) + C(4, 4) + C(5, 5)) / 3.0;
  const double residual = (C - cubic_voigt(c11, c12, c44)).norm() / C.norm();
  return {c11, c12, c44, 2.0 * c44 / (c11 - c12), residual};
}

Isotropic isotropic_projection(const Mat6& C) {
  const double diag = C(0, 0) + C(1, 1) + C(2, 2);
  const double off = 0.5 * (C(0, 1) + C(1, 0) + C(0, 2) + C(2, 0) + C(1, 2) + C(2, 1));
  const double shear = C(3, 3) + C(4, 4) + C(5, 5);
  const double K = (diag + 2.0 * off) / 9.0;
  const double G = (diag - off + 3.0 * shear) / 15.0;
  return {K, G, 9.0 * K * G / (3.0 * K + G), (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G))};
}

namespace {

// docs/derivations.md §3 unified formula: the effective shear modulus for a comparison medium (K, G0).
// G0 = min(G1, G2) gives HS-, G0 = max(G1, G2) gives HS+, the fixed point G = G_eff(G) is self-consistent.
double comparison_medium_shear(double K, double G1, double G2, double G0) {
  const double g_star = G0 * (9.0 * K + 8.0 * G0) / (6.0 * (K + 2.0 * G0));
  return 5.0 / (2.0 / (G1 + g_star) + 3.0 / (G2 + g_star)) - g_star;
}

// Positive root of 8G^3 + (5C11 + 4C12)G^2 - C44(7C11 - 4C12)G - C44(C11 - C12)(C11 + 2C12) = 0
// (Hershey 1954 / Kroener 1958). Coefficient signs (+,+,-,-) give exactly one positive root (Descartes);
// the polynomial is negative at 0 and the root lies between the Reuss and Voigt moduli, so bisection
// on that bracket converges to it.
double self_consistent_shear(double C11, double C12, double C44, double lo, double hi) {
  const auto p = [&](double G) {
    return ((8.0 * G + (5.0 * C11 + 4.0 * C12)) * G - C44 * (7.0 * C11 - 4.0 * C12)) * G -
           C44 * (C11 - C12) * (C11 + 2.0 * C12);
  };
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (p(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

CubicBounds cubic_polycrystal_bounds(double C11, double C12, double C44) {
  const double K = (C11 + 2.0 * C12) / 3.0;
  const double G1 = 0.5 * (C11 - C12);
  const double G2 = C44;
  if (!(G1 > 0.0 && G2 > 0.0 && K > 0.0))
    throw InputError("cubic_polycrystal_bounds: the crystal must be stable (C11 > |C12|, C11 + 2 C12 > 0, C44 > 0)");
  const double g_voigt = (C11 - C12 + 3.0 * C44) / 5.0;
  const double g_reuss = 5.0 * (C11 - C12) * C44 / (4.0 * C44 + 3.0 * (C11 - C12));
  const double g_lower = comparison_medium_shear(K, G1, G2, std::min(G1, G2));
  const double g_upper = comparison_medium_shear(K, G1, G2, std::max(G1, G2));
  const double g_sc = self_consistent_shear(C11, C12, C44, g_reuss, g_voigt);
  return {K, g_voigt, g_reuss, 0.5 * (g_voigt + g_reuss), g_lower, g_upper, g_sc};
}

double symmetric_asymmetry(const Mat6& C) { return (C - C.transpose()).norm() / C.norm(); }

}  // namespace demcp
