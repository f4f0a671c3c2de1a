// SPDX-License-Identifier: MIT
// Linear stability of a system at rest (docs/derivations.md §2.3 "stability rule", §8 T3 and T4): the extreme
// eigenvalues of the mass-weighted Hessian A = M^-1/2 H M^-1/2 over translations and rotations of the
// free elements. A negative eigenvalue is a mode whose amplitude grows exponentially: the parameters
// (a negative part of ΔC not carried by the pair bonds, negative springs) describe no stable solid.
// Matrix-free: A·v from central differences of the forces the time step computes, so every force
// law the engine has (bonds, many-body, contact) is checked as it is run; Lanczos for the extremes.
#pragma once
#include <cstddef>

#include "demcp/model/system.hpp"

namespace demcp {

struct StabilitySettings {
  int iterations = 300;     // Lanczos steps (each two force evaluations); fewer when the space is smaller
  double tolerance = 1e-6;  // unstable when λ_min < −tolerance · λ_max (finite-difference noise ≈ 1e-10)
  double displacement = 1e-6;  // largest perturbation of a Hessian-vector product, in mean radii
};

struct StabilityReport {
  double lambda_min, lambda_max;  // extreme Ritz values of A (1/s²); ω² of the softest and stiffest modes
  double residual_min;            // Lanczos residual bound of λ_min (1/s²)
  int iterations;                 // Lanczos steps taken
  std::size_t dofs;               // 6 × free elements, less the 3 rigid translations of a periodic cell
  bool stable;                    // λ_min >= −tolerance · λ_max
};

// Runs the check on a copy of `s`: damping and failure off, positions and rotations perturbed about
// the current state. The many-body data of `s` must be current (backend::refresh_manybody).
// Deterministic (fixed start vector).
StabilityReport check_stability(const System& s, const StabilitySettings& settings = {});

}  // namespace demcp
