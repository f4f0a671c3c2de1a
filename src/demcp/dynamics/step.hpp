// SPDX-License-Identifier: MIT
#pragma once
#include "demcp/dynamics/system.hpp"

namespace demcp {

// Force evaluation as the step does it (stages 3-5: resultants, then damping, which uses the current
// velocities), for set-up, resume and the probes; measure fills s.measures (grip reactions and the
// quasi-static figures).
void evaluate_forces(System& s, bool measure);

// One time step of velocity Verlet; the order of work is in the body (docs/ARCHITECTURE.md).
void step(System& s, bool measure);

// Critical time step estimate from per-element stiffness sums (THEORY.md §6):
// √2 · min_i min(√(m_i/K_tr,i), √(I_i/K_rot,i)), exact for FCC bonded spheres (T8). K_tr includes
// the many-body term's bound (cpu::add_manybody_stiffness), so refresh_manybody must be current.
double critical_timestep(const System& s);

}  // namespace demcp
