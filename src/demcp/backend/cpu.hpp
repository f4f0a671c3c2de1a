// SPDX-License-Identifier: MIT
// The CPU back-end: the loops that run each stage of the time step over the state, with OpenMP.
// Physics comes from the evaluators in bonds/ and dynamics/; this file decides only how to loop.
// Small systems run serially (the `if` clauses): a parallel region costs more than a tiny loop.
// Each loop writes to arrays indexed by its own loop variable, so 1 or N threads give the same bits
// (STYLE.md B6): bonds are evaluated into bond-indexed outputs, then each element gathers its own.
#pragma once
#include "demcp/dynamics/system.hpp"

namespace demcp::cpu {

// Stage: evaluate every bond into bond-indexed outputs and flag bonds whose strength is exceeded.
void evaluate_bonds(System& s);
// Stage: per element, add the outputs of its bonds in bond-id order; measure grip reactions.
void gather_forces(System& s);
// Stage: replace resultant forces and moments by their locally damped values (free elements only);
// when measure is set, also fill s.measures' quasi-static figures.
void damp_forces(System& s, bool measure);
// Stage: v += ½ dt F/m and ω += ½ dt M/I for free elements.
void half_kick(System& s);
// Stage: x += dt v for all elements (grips move at their prescribed velocity).
void drift(System& s);
// Collects flagged bonds into s.events in id order.
void collect_bond_events(System& s);
// Kinetic energy of all elements, translational and rotational (J), with the true (unscaled) inertia
// if inv_mass has been density-scaled the caller must account for it.
double kinetic_energy(const System& s);
// Elastic energy stored in all intact bonds (J).
double bond_energy(const System& s);

}  // namespace demcp::cpu
