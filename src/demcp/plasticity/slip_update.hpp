// SPDX-License-Identifier: MIT
// DAMASK's phenopowerlaw (Roters et al., Comput. Mater. Sci. 158, 420 (2019)) on the slip systems of
// one element, and the update of its state over one time step (docs/crystal_plasticity.md):
//   γ̇_α = γ̇₀ |τ_α/ξ_α|ⁿ sgn τ_α
//   ξ̇_α = h₀ |1 − ξ_α/ξ∞|ᵃ sgn(1 − ξ_α/ξ∞) Σ_β h_αβ |γ̇_β|   (the saturation of the receiving system α)
#pragma once
#include <algorithm>
#include <cmath>

#include "demcp/plasticity/slip_systems.hpp"

namespace demcp {

// The law's parameters; a run's come from the plasticity.* keys (their defaults in the parameter
// table, model/model.hpp), a test sets its own.
struct SlipLaw {
  double crss = 0;                // ξ₀ (Pa)
  double saturation_crss = 0;     // ξ∞ (Pa)
  double hardening_modulus = 0;   // h₀ (Pa)
  double hardening_exponent = 0;  // a
  double rate_exponent = 1;       // n
  double reference_rate = 0;      // γ̇₀ (1/s)
};

// rⁿ for r ≥ 0, capped at e³⁰⁰ so that a far over-stressed trial state gives a huge but finite rate
// (and slope, and Newton matrix), which the implicit update then brings down. Evaluated for every
// system of every element at every Newton iteration: by repeated squaring where n is a whole number
// up to 64 (the usual 20 or 50: a few multiplications instead of a log and an exp), else exp(n ln r).
inline double rate_power(double r, double n) {
  constexpr double cap = 1.9424263952412559e130;  // e³⁰⁰
  const int whole = static_cast<int>(n);
  if (whole == n && whole <= 64) {
    double power = 1, base = r;
    for (int k = whole; k > 0; k >>= 1) {
      if (k & 1) power *= base;
      base *= base;
    }
    return std::min(power, cap);
  }
  return std::exp(std::min(n * std::log(r), 300.0));
}

// γ̇ of one system.
inline double slip_rate(const SlipLaw& law, double tau, double xi) {
  const double rate = law.reference_rate * rate_power(std::abs(tau) / xi, law.rate_exponent);
  return tau < 0 ? -rate : rate;
}

// h₀ |1 − ξ/ξ∞|ᵃ sgn(1 − ξ/ξ∞): the hardening per unit of (interaction-weighted) slip.
inline double hardening_slope(const SlipLaw& law, double xi) {
  const double x = 1.0 - xi / law.saturation_crss;
  // Saturation is a fixed point, also for a = 0 (where pow gives 0⁰ = 1 and ξ would chatter about ξ∞).
  if (x == 0) return 0;
  const double h = law.hardening_modulus * std::pow(std::abs(x), law.hardening_exponent);
  return x < 0 ? -h : h;
}

struct SlipStep {
  SlipVector dgamma;  // slip of each system over the step
  SlipVector tau;     // resolved shear stress at the end of the step (Pa)
  int iterations;     // Newton iterations (0: the explicit rate was accurate enough)
};

// The slip of one element over dt, backward Euler with the element's elastic feedback: the
// element's bonds act as an isotropic medium of shear modulus μ, so its stress after the step is
//   σ = σ_trial − 2μ sym ΔL_p,  Δγ_α = dt γ̇(m_α·σ, ξ_α)      (Mandel vectors m_α = schmid_basis),
// σ_trial the stress before this step's slip. Explicit where every system's dt ∂γ̇/∂τ μ is below
// 1e-3 (backward and forward Euler then differ by less than that fraction). Otherwise Newton on
// the stress: R(σ) = σ − σ_trial + 2μ Σ_α Δγ_α(σ) m_α is the gradient of a convex function (γ̇ rises
// with τ), its Jacobian I + 2μ Σ dt ∂γ̇/∂τ m_α m_αᵀ is symmetric positive definite, and from the trial
// state Newton comes down monotonically: each step lowers an over-stressed system's τ by at least
// about τ/n, then converges quadratically. It cannot slip past the stress it relaxes, and it solves in 6 stress components what
// would be 12 slips, which are not unique (the Schmid tensors span 5 dimensions). Tested for n up
// to 50 and trial stresses up to about 2.5 ξ (tests/unit/plasticity/test_slip_update.cpp); far
// beyond (tens of ξ), the Newton matrix mixes scales beyond double precision and the solve stalls (a run's
// trial states are one step's elastic increment past a converged state).
SlipStep slip_step(const SlipLaw& law, const SchmidBasis& M, const Vec6& sigma_trial, const SlipVector& xi,
                   double mu, double dt);

// ξ after a step of slip Δγ (explicit in ξ). The law's fixed point is ξ∞: a step that would cross it
// stops there (exact for the law, which reaches ξ∞ in finite slip for a < 1 and never crosses it).
void harden(const SlipLaw& law, const SlipMatrix& h, const SlipVector& dgamma, SlipVector& xi);

// Plastic velocity gradient increment ΔL_p = Σ_α Δγ_α s_α ⊗ n_α (crystal frame).
Mat3 plastic_increment(const SlipSystems& systems, const SlipVector& dgamma);

// Rotation matrix exp([w]×) of a rotation vector w (Rodrigues).
Mat3 rotation_from_vector(const Vec3& w);

// The axial vector w of the skew part of M: skew(M) v = w × v.
inline Vec3 axial_vector(const Mat3& M) {
  return 0.5 * Vec3(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
}

// The lattice's sample → crystal matrix g after a step in which the element's material turned by
// the spin increment dw (sample frame, rotation vector) and slipped by ΔL_p (sample frame): the
// lattice turns by the elastic spin, dw less the plastic spin axial(skew ΔL_p), so g ← g exp(−[w_e]×).
inline Mat3 rotate_lattice(const Mat3& g, const Vec3& dw, const Mat3& dLp_sample) {
  return g * rotation_from_vector(dw - axial_vector(dLp_sample)).transpose();
}

// Best-fit velocity gradient of an element's neighbourhood (the rate analogue of the best-fit F of
// analysis/local_strain): L = (Σ_j Δv_j ⊗ x_j)(Σ_j x_j ⊗ x_j)⁻¹ from the sums over its bonded
// neighbours. Zero where the neighbours do not span 3D (det below 1e-12 of the scale, as OVITO).
inline Mat3 best_fit_velocity_gradient(const Mat3& sum_dv_x, const Mat3& sum_x_x) {
  const double scale = sum_x_x.trace();
  const double det = sum_x_x.determinant();
  if (!(det > 1e-12 * scale * scale * scale)) return Mat3::Zero();
  return sum_dv_x * sum_x_x.inverse();
}

}  // namespace demcp
