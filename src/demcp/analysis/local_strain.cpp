// SPDX-License-Identifier: MIT
#include "demcp/analysis/local_strain.hpp"

#include <cmath>

namespace demcp {

bool invert_reference_fabric(const Vec3* ref_vectors, int count, Mat3& V_inv) {
  V_inv.setZero();
  if (count < 3) return false;
  Mat3 V = Mat3::Zero();
  double sum_sq = 0.0;
  for (int n = 0; n < count; ++n) {
    V.noalias() += ref_vectors[n] * ref_vectors[n].transpose();
    sum_sq += ref_vectors[n].squaredNorm();
  }
  // OVITO tests det V ≤ 1e-12·Σ|X|², which compares m⁶ with m² and so depends on the length unit
  // (with SI lengths of 1e-5 m every neighbourhood would be rejected). (Σ|X|²)³ has the units of
  // det V; for an isotropic shell det V = (Σ|X|²)³/27, so 1e-12 flags only near-coplanar sets.
  const double det = V.determinant();
  if (!(det > 1e-12 * sum_sq * sum_sq * sum_sq)) return false;
  V_inv = V.inverse();
  return true;
}

double von_mises_shear(const Mat3& E) {
  const double dxy = E(0, 0) - E(1, 1);
  const double dxz = E(0, 0) - E(2, 2);
  const double dyz = E(1, 1) - E(2, 2);
  return std::sqrt(E(0, 1) * E(0, 1) + E(0, 2) * E(0, 2) + E(1, 2) * E(1, 2) +
                   (dxy * dxy + dxz * dxz + dyz * dyz) / 6.0);
}

LocalStrain local_strain(const Vec3* ref_vectors, const Vec3* cur_vectors, int count) {
  LocalStrain out{Mat3::Zero(), Mat3::Zero(), 0.0, 0.0, 0.0, false};
  Mat3 V_inv;
  if (!invert_reference_fabric(ref_vectors, count, V_inv)) return out;
  Mat3 W = Mat3::Zero();
  for (int n = 0; n < count; ++n) W.noalias() += cur_vectors[n] * ref_vectors[n].transpose();
  out.F = W * V_inv;
  out.E_green = 0.5 * (out.F.transpose() * out.F - Mat3::Identity());
  out.shear_von_mises = von_mises_shear(out.E_green);
  out.volumetric = out.E_green.trace() / 3.0;
  // Direct sum rather than Σ|x|² − tr(W V⁻¹ Wᵀ): no cancellation when D²min ≪ Σ|x|².
  out.d2min = d2min_affine(ref_vectors, cur_vectors, count, out.F);
  out.valid = true;
  return out;
}

double d2min_affine(const Vec3* ref_vectors, const Vec3* cur_vectors, int count,
                    const Mat3& F_macro) {
  double sum = 0.0;
  for (int n = 0; n < count; ++n) sum += (cur_vectors[n] - F_macro * ref_vectors[n]).squaredNorm();
  return sum;
}

}  // namespace demcp
