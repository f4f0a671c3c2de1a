// SPDX-License-Identifier: MIT
// Many-body local-strain correction of one element (docs/derivations.md §2.3, eq. 2.3): an energy
// E_i = ½ Ω_i E:ΔC:E on the Green–Lagrange strain of the best-fit deformation gradient F_i of its
// bonded neighbours, added to the pair bonds so that C_eff = C_pair + ΔC under affine strain on any
// packing. Finite-strain form; E_i is invariant under rigid rotation of the deformed neighbourhood.
// Vectors are neighbour minus element: X_ij in the reference configuration, x_ij now (m).
#pragma once
#include "demcp/core/math.hpp"

namespace demcp {

struct ManyBodyPrecompute {
  Mat3 V_inv;  // (Σ_j X_ij X_ijᵀ)⁻¹ (m⁻²); zero when invalid
  bool valid;  // false: < 3 neighbours or coplanar ones, and the element then contributes nothing
};

// V_i⁻¹ of the reference bond vectors, with the degeneracy test of local_strain (docs/derivations.md §5):
// recompute it over the intact bonds whenever a bond of the element breaks or reforms.
ManyBodyPrecompute manybody_precompute(const Vec3* X, int count);

// Returns E_i (J) and writes f_neighbours[j] = −∂E_i/∂x_j = −Ω F S V⁻¹ X_ij (N), S = ΔC:E.
// The caller applies the force on element i itself, f_i = −Σ_j f_neighbours[j] (E_i depends on
// x_j − x_i only). The torque Σ x_ij × f_j vanishes because Ω F S Fᵀ is symmetric.
// omega: element volume Ω_i (m³). dC: 6×6 Voigt ΔC in the sample frame (Pa), symmetric (it is a
// second derivative of an energy). An invalid precompute gives E_i = 0 and zero forces.
// No allocation.
double manybody_energy_forces(const Vec3* X, const Vec3* x, int count,
                              const ManyBodyPrecompute& pre, double omega, const Mat6& dC,
                              Vec3* f_neighbours);

// The term's best-fit deformation gradient F = I + Σ_j (x_j − X_j) X_jᵀ V⁻¹ (as in
// manybody_energy_forces); the identity for an invalid precompute. No allocation.
Mat3 manybody_deformation_gradient(const Vec3* X, const Vec3* x, int count, const ManyBodyPrecompute& pre);

// The rotation R of the polar decomposition F = R U (U symmetric positive definite); the identity when
// det F ≤ 0 (an inverted neighbourhood has no such decomposition).
Mat3 polar_rotation(const Mat3& F);

// Largest |eigenvalue| of ΔC as a map of symmetric strain tensors (its Mandel form W ΔC W,
// W = diag(1, 1, 1, √2, √2, √2)): ½ E:ΔC:E <= ½ λ |E|². For cubic ΔC: max(|d11 + 2 d12|, |d11 − d12|, 2|d44|).
double strain_eigenvalue_bound(const Mat6& dC);

// Translational stiffness bound of one element's term at its reference (the time-step estimate's
// share of it, docs/derivations.md §2.3 and §6): with g_j = V⁻¹ X_j, g_i = −Σ_j g_j, the 3×3 blocks of the
// term's Hessian obey |H_ab| <= Ω λ |g_a| |g_b|, so its Gershgorin row sums are Ω λ |g_a| Σ_b |g_b|.
// Writes half of each row sum (the convention of the pair sums, whose row sum is twice the diagonal)
// into k_neighbours[j] and returns the element's own. Zero for an invalid precompute. No allocation.
double manybody_stiffness_bound(const Vec3* X, int count, const ManyBodyPrecompute& pre, double omega,
                                double lambda, double* k_neighbours);

// ΔC = K_v I⊗I (docs/derivations.md §2.2–2.3): E_i = ½ K_v Ω_i (tr E)², the volumetric term exact under
// affine strain on any packing. Its eigenvalues are 3K_v and 0 (five times), so it is positive
// semi-definite for K_v ≥ 0 and cannot destabilise the pair model.
Mat6 volumetric_dC(double K_v);

}  // namespace demcp
