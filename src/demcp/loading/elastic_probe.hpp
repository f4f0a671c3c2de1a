// SPDX-License-Identifier: MIT
// The elastic probe (docs/model.md §7, docs/derivations.md §4): a periodic cell, ±h affine strain in each of
// the six Voigt components, static relaxation (conjugate gradient on the linearised problem,
// loading/linear_response.hpp), Love–Weber stress, central differences give the 6×6 stiffness C.
#pragma once
#include "demcp/core/math.hpp"
#include "demcp/model/system.hpp"

namespace demcp {

// Love–Weber stress (1/V) Σ_b f_b ⊗ l_b over all bonds of the last force evaluation, symmetrised
// (docs/derivations.md §1.1); tension positive. V is the periodic cell's volume.
Mat3 love_weber_stress(const System& s);

// Strain tensor of Voigt component J (0..5: 11,22,33,23,13,12) with engineering shear value h.
Mat3 voigt_strain(int component, double h);

struct ProbeSettings {
  double strain = 1e-5;
  double relax_tolerance = 1e-8;  // stop when mean unbalanced force / mean bond force is below this
  int max_iterations = 20000;     // conjugate-gradient iterations per strain component
};

struct StiffnessMeasurement {
  Mat6 C;             // relaxed, symmetrised (Pa)
  Mat6 C_unrelaxed;   // affine (Born) part, before relaxation
  double asymmetry;   // ||C - Cᵀ|| / ||C|| before symmetrisation
  int max_iterations_used;  // most conjugate-gradient iterations over the 6 strain components
  double worst_residual;  // largest final unbalanced-force ratio over the 6 relaxations
  bool negative_curvature;  // some relaxation met an unstable mode (StaticResult)
};

// Measures C of a periodic system at rest; the system itself is not changed. Bond failure is off
// during the probe.
StiffnessMeasurement measure_stiffness(const System& reference, const ProbeSettings& settings);

// Scales element inertia up so every element's own critical step is at least dt / safety: a
// quasi-static problem's answer does not depend on mass, and equal local steps relax it fastest
// (docs/derivations.md §6).
void scale_inertia_to_timestep(System& s, double dt, double safety);

}  // namespace demcp
