// SPDX-License-Identifier: MIT
// Best-fit local deformation gradient of a neighbourhood, its Green–Lagrange strain and D²min
// (Falk & Langer 1998; OVITO AtomicStrainModifier conventions, docs/derivations.md §5; docs/model.md §8).
// Vectors are neighbour minus centre: ref_vectors X_n in the reference configuration, cur_vectors
// x_n now, both in metres. No allocation: safe to call per element per step.
#pragma once
#include "demcp/core/math.hpp"

namespace demcp {

struct LocalStrain {
  Mat3 F;                  // best-fit deformation gradient, x ≈ F X
  Mat3 E_green;            // ½(FᵀF − I)
  double shear_von_mises;  // OVITO ShearStrain (Shimizu–Ogata–Li η^Mises)
  double volumetric;       // tr(E)/3 (OVITO VolumetricStrain)
  double d2min;            // Σ|x − F X|² (m²), not divided by the neighbour count
  bool valid;              // false: < 3 neighbours or coplanar ones; all outputs are then 0
};

// V = Σ X Xᵀ and V⁻¹. Returns false (V_inv left zero) when count < 3 or det V ≤ 1e-12·(Σ|X|²)³:
// the one degeneracy criterion of the strain analysis and the many-body term (docs/derivations.md §2.3).
bool invert_reference_fabric(const Vec3* ref_vectors, int count, Mat3& V_inv);

// F = W V⁻¹ with W = Σ x Xᵀ, then E, the shear and volumetric invariants and D²min.
LocalStrain local_strain(const Vec3* ref_vectors, const Vec3* cur_vectors, int count);

// D²min against a prescribed (macroscopic) deformation gradient: Σ|x − F_macro X|² (m²)
// (docs/model.md §8, the variant the paper may have used).
double d2min_affine(const Vec3* ref_vectors, const Vec3* cur_vectors, int count,
                    const Mat3& F_macro);

// OVITO ShearStrain of a symmetric strain tensor:
// sqrt(E_xy² + E_xz² + E_yz² + [(E_xx−E_yy)² + (E_xx−E_zz)² + (E_yy−E_zz)²]/6).
double von_mises_shear(const Mat3& E);

}  // namespace demcp
