// SPDX-License-Identifier: MIT
// Slip systems of cubic crystals in the crystal frame (docs/crystal_plasticity.md): FCC {111}<110>
// in DAMASK's order (lattice.f90, Schmid–Boas labels B2 B4 B5 C1 C3 C5 A2 A3 A6 D1 D4 D6) and BCC
// {110}<111> in FEPX's order. Each system is a unit slip direction s and a unit plane normal n.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "demcp/core/math.hpp"
#include "demcp/core/slip_state.hpp"

namespace demcp {

enum class Lattice : std::uint8_t { fcc, bcc };

struct SlipSystem {
  Vec3 s;  // slip direction (unit)
  Vec3 n;  // slip-plane normal (unit)
};

using SlipSystems = std::array<SlipSystem, slip_system_count>;
using SlipMatrix = Eigen::Matrix<double, slip_system_count, slip_system_count>;

// The twelve systems of the lattice, in the order above.
const SlipSystems& slip_systems(Lattice lattice);

// Schmid tensor P = s ⊗ n: τ = s·σ·n = σ : P, and a slip γ shears by L_p = γ P.
inline Mat3 schmid_tensor(const SlipSystem& sys) { return sys.s * sys.n.transpose(); }

// Schmid factor cos φ cos λ of a tensile axis (any length): (s·a)(n·a)/|a|², signed.
inline double schmid_factor(const SlipSystem& sys, const Vec3& axis) {
  return sys.s.dot(axis) * sys.n.dot(axis) / axis.squaredNorm();
}

// sym P_α : sym P_β. A slip Δγ_β of an element whose bonds act as an isotropic elastic medium of
// shear modulus μ lowers τ_α by 2μ (sym P_α : sym P_β) Δγ_β (μ Δγ on its own system, where the
// entry is ½): the elastic feedback the slip update solves with.
SlipMatrix schmid_interaction(Lattice lattice);

// Column α: sym P_α in Mandel notation (11, 22, 33, √2·23, √2·13, √2·12), an orthonormal basis of
// symmetric tensors, so that sym P_α : sym P_β = m_α · m_β and schmid_interaction = MᵀM.
using SchmidBasis = Eigen::Matrix<double, 6, slip_system_count>;
SchmidBasis schmid_basis(Lattice lattice);

// A symmetric tensor in Mandel notation (the order above): τ_α = m_α · mandel(σ).
inline Vec6 mandel(const Mat3& S) {
  const double r2 = std::sqrt(2.0);
  Vec6 v;
  v << S(0, 0), S(1, 1), S(2, 2), r2 * S(1, 2), r2 * S(0, 2), r2 * S(0, 1);
  return v;
}

// Hardening matrix h_αβ: 1 on the diagonal and for coplanar systems (the same plane), q otherwise.
SlipMatrix hardening_matrix(Lattice lattice, double latent_ratio);

}  // namespace demcp
