// SPDX-License-Identifier: MIT
// Bond failure, reformation and hardening rules (docs/model.md §3 and §5), as small pure functions.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "demcp/model/model.hpp"

namespace demcp {

enum class FailureMode : std::uint8_t { none = 0, tension = 1, shear = 2 };

// Tension is checked first: a bond over both limits counts as a tensile failure. Written without
// branches, so the bond loop that calls it vectorises.
inline FailureMode failure_mode(const StrengthRules& rules, double sigma, double tau, double normal_stress,
                                double tensile_strength, double cohesion) {
  const bool tension = rules.break_in_tension & (sigma >= tensile_strength);
  const bool shear = rules.break_in_shear & (tau >= cohesion - normal_stress * rules.tan_friction);
  return static_cast<FailureMode>(int{tension} + 2 * int{!tension & shear});
}

// A failed bond re-forms while the pair is still close to its original bonded geometry: neither the gap
// opening nor the accumulated slip at the contact exceeds delta_max (docs/model.md §5).
inline bool may_reform(double gap_opening, double slip, double delta_max) {
  return std::max(gap_opening, slip) < delta_max;
}

// One hardening increment h of a shear strength τ_c: τ_c(1 + h) (docs/model.md §5), or with a saturation
// strength τ_sat > 0, τ_c(1 + h(1 − τ_c/τ_sat)): the increment vanishes as τ_c approaches τ_sat (a
// Voce-like law), and a bond at or above τ_sat no longer hardens.
inline double hardened_strength(double strength, double h, double saturation) {
  const double room = saturation > 0 ? std::max(0.0, 1.0 - strength / saturation) : 1.0;
  return strength * (1.0 + h * room);
}

// Scheme (iii): increment at distance d between bond centres, h0 exp(-α d / d̄), zero below the cutoff.
inline double exponential_hardening(double h0, double alpha, double distance, double mean_diameter,
                                    double cutoff) {
  const double h = h0 * std::exp(-alpha * distance / mean_diameter);
  return h < cutoff ? 0.0 : h;
}

// Distance beyond which scheme (iii) gives nothing.
inline double exponential_hardening_reach(double h0, double alpha, double mean_diameter, double cutoff) {
  return h0 <= cutoff ? 0.0 : std::log(h0 / cutoff) * mean_diameter / alpha;
}

}  // namespace demcp
