// SPDX-License-Identifier: MIT
// The back-end interface: every loop over the state that the time step (dynamics/step.cpp), the static
// solver (loading/linear_response.cpp), the probes and the tensile rig run, and the thread policy
// (threads.hpp). This is the list a second back-end implements; the physics it calls are the pure
// evaluators of bonds/, manybody/ and model/. The CPU back-end implements it with OpenMP (cpu.cpp,
// manybody_stage.cpp, contact_stage.cpp, parallel.hpp; its own helpers in backend::cpu, gather.hpp):
// small systems run serially (the `if` clauses), as a parallel region costs more than a tiny loop;
// each loop writes to arrays indexed by its own loop variable, so 1 or N threads give the same bits:
// bonds are evaluated into bond-indexed outputs, then each element gathers its own.
// What a distributed back-end would need beyond this list: docs/ARCHITECTURE.md.
#pragma once
#include <vector>

#include "demcp/backend/parallel.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/model/system.hpp"

namespace demcp::backend {

// Stage: evaluate every bond into bond-indexed outputs and flag bonds whose strength is exceeded.
void evaluate_bonds(System& s);
// Many-body term (docs/derivations.md §2.3). Recomputes its data: when the adjacency
// changed, the bond slots, Ω_i and ΔC per grain; then the reference vectors (each bond's ref_branch,
// its branch at its last (re)formation) and V_i⁻¹ over the intact bonds.
// Does nothing (and frees the data) when manybody.type is none.
void refresh_manybody(System& s);
// Stage, between evaluate_bonds and gather_forces: per element, its term's forces on its neighbours.
// (Element i's term puts f_ij on j and −f_ij on i, so bond b = (i, j) carries f_ij − f_ji on j.)
// Skipped when manybody.type is none.
void evaluate_manybody(System& s);
// The pair force f_ij − f_ji that the term puts on j along bond b at the last evaluation (zero when off),
// for the Love–Weber stress. Kept apart from the bond's force_j, whose torques follow from it alone.
Vec3 manybody_pair_force(const System& s, std::uint32_t b);
// Many-body energy Σ_i E_i (J) at the current positions; refresh_manybody must be current.
double manybody_energy(const System& s);
// Adds each element's share of the many-body term's translational stiffness (manybody_stiffness_bound
// over every element's term) to k_tr, sized to the elements; refresh_manybody must be current.
// Nothing when manybody.type is none. For the time-step estimates, not the step.
void add_manybody_stiffness(const System& s, std::vector<double>& k_tr);
// Stage: per element, add the outputs of its bonds in bond-id order.
void gather_forces(System& s);
// Stage (contact on): refresh the contact list if stale and evaluate each contact's force.
void evaluate_contacts(System& s);
// s.measures from the resultants before damping: the grip reactions and the quasi-static figures
// (mean unbalanced force of the free elements, mean bond force). Only recorded steps need them.
void measure_balance(System& s);
// Stage: replace resultant forces and moments by their locally damped values (free elements only).
void damp_forces(System& s);
// The step's damping and second half kick in one pass: damp_forces, then v += ½ dt F/m and
// ω += ½ dt M/I for free elements, with the damped resultants (which stay stored, as damp_forces leaves them).
void damp_and_half_kick(System& s);
// Stages 1 and 2 of the step in one pass over the elements: the half kick, then x += dt v for all
// elements (grips move at their prescribed velocity).
void half_kick_and_drift(System& s);
// Collects flagged bonds into s.bond_events.flagged in id order.
void collect_bond_events(System& s);
// Rewiring stage (docs/model.md §5): collects into s.rewiring.new_pairs, sorted by (i, j), every pair within the
// bonding gap that has no bond in any state (cell-grid search, serial: the order is fixed).
void collect_rewiring_pairs(System& s);
// Kinetic energy of all elements, translational and rotational (J), with the inertia the dynamics use
// (density-scaled when density scaling is on).
double kinetic_energy(const System& s);
// The same over the free elements only: the specimen's own motion, without the grips' prescribed one
// (which is there even when the specimen is at rest).
double free_kinetic_energy(const System& s);
// Elastic energy stored in all intact bonds (J).
double bond_energy(const System& s);
// Crystal plasticity (slip_stage.cpp, docs/crystal_plasticity.md). setup_slip sizes the slip stage's
// data and, unless a checkpoint's state is already there, sets each element's lattice from its grain,
// ξ to plasticity.crss and γ to zero; nothing (and frees it all) when plasticity.model is bonds.
void setup_slip(System& s);
// Stage, after the forces of the step: per element the stress of its bonds, the slip, the lattice's
// turn; then every bond's reference state carried by the plastic deformation. Skipped when off.
void slip_stage(System& s);
// Passes of the slip stage's neighbourhood smoothing S on a per-element field, in place (scratch: a
// buffer of the same size). S is self-adjoint in the volume-weighted inner product and keeps a
// uniform field; its weights are those of the last slip_stage (they follow the intact bonds).
void smooth_element_field(const System& s, int passes, std::vector<Mat3>& field, std::vector<Mat3>& scratch);
// The second half of slip_stage: every intact bond's rest length, shear force and many-body reference
// carried by the mean of its two ends' plastic deformation over the step (s.slip.dLp, smoothed by the stage).
void carry_bond_references(System& s);
// Σ_e of the plastic work of every element so far (J); 0 when off.
double plastic_work(const System& s);
// The many-body term's reference vectors and V_i⁻¹ from the bonds' ref_branch, per element in
// parallel (after the slip stage moved them).
void refresh_manybody_references(System& s);

}  // namespace demcp::backend
