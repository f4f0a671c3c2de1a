// SPDX-License-Identifier: MIT
#pragma once
#include "demcp/model/system.hpp"

namespace demcp {

// Stages 3 and 4 of the step: every contribution to each element's resultant force and moment,
// undamped (bonds, many-body term, contacts), and the bonds' failure flags.
void accumulate_forces(System& s);

// Force evaluation as the step does it (stages 3-5: resultants, then damping, which uses the current
// velocities), for set-up, resume and the probes; measure fills s.measures (grip reactions and the
// quasi-static figures).
void evaluate_forces(System& s, bool measure);

// One time step of velocity Verlet; the order of work is in the body (docs/ARCHITECTURE.md).
void step(System& s, bool measure);

// Critical time step estimate from per-element stiffness sums (docs/derivations.md §6):
// √2 · min_i min(√(m_i/K_tr,i), √(I_i/K_rot,i)), exact for FCC bonded spheres (T8). K_tr includes
// the many-body term's bound (backend::add_manybody_stiffness), so refresh_manybody must be current.
// With contact on, every bond's normal spring counts at least the contact's stiffness and a failed
// bond's pair the contact's: the contacts that take over from failed bonds are foreseen, those of
// pairs never bonded are not.
double critical_timestep(const System& s);

// The same for one element, from its bonds alone (the many-body term's bound is not included).
double element_critical_timestep(const System& s, std::uint32_t el);

// After rewiring appended bonds [first_new_bond, size): lowers s.dt to s.dt_fraction times the critical
// step of each free element they join, where that is smaller (s.dt_fraction 0: no check). Deterministic:
// bond order, no allocation.
void limit_timestep_to_new_bonds(System& s, std::uint32_t first_new_bond);

}  // namespace demcp
