// SPDX-License-Identifier: MIT
// The System: a Model plus the State it acts on (core/state.hpp), with what the stages derive from
// them (the bond adjacency, the terms' caches) and each stage's scratch.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "demcp/core/state.hpp"
#include "demcp/manybody/local_strain_energy.hpp"
#include "demcp/model/model.hpp"
#include "demcp/neighbor/pair_search.hpp"

namespace demcp {


// What an element's unbalanced resultant counts in the quasi-static measure: the norm of the force
// and the moment in force units, (F, M/R) with R the element's radius (the tangential force at its
// surface that carries the moment). Without the moment, an element balanced in force but not in
// moment (a rotated anisotropic lattice after an affine strain) would count as at rest.
inline double unbalanced_magnitude(const Vec3& force, const Vec3& torque, double radius) {
  return std::sqrt(force.squaredNorm() + torque.squaredNorm() / (radius * radius));
}

// Measurements of the last measured force evaluation (evaluate_forces or step with measure set), for
// the grips and the quasi-static check; an evaluation without measure leaves them as they were.
struct StepMeasures {
  Vec3 grip_force_bottom = Vec3::Zero();  // resultant force on the bottom-grip elements (N)
  Vec3 grip_force_top = Vec3::Zero();
  double mean_unbalanced_force = 0;  // over free elements, of unbalanced_magnitude (N)
  double mean_bond_force = 0;        // over intact bonds (N)

  // The quasi-static measure (docs/model.md §6): mean unbalanced force over mean bond force.
  double unbalanced_ratio() const { return mean_bond_force > 0 ? mean_unbalanced_force / mean_bond_force : 0.0; }
};

// Precomputed data and scratch of the many-body term (docs/model.md §4, docs/derivations.md §2.3), empty when it is off.
// Per adjacency entry k (element e, bond b): the reference vector X_active from e to the other end of b,
// ± the bond's ref_branch (its branch at its last (re)formation), zero once b has failed (a zero vector
// adds nothing to V, W or the forces, so failed bonds drop out without reordering); and e's term's
// force on that neighbour.
struct ManyBodyData {
  std::vector<Vec3> X_active;              // per entry (m)
  std::vector<Vec3> x;                     // per entry, scratch: current vector (m)
  std::vector<Vec3> f;                     // per entry: force of the element's term on the neighbour (N)
  std::vector<std::uint32_t> slot;         // per bond end 2b + (1 at the j end): its adjacency entry
  std::vector<ManyBodyPrecompute> pre;     // per element: V⁻¹ over intact bonds, validity
  std::vector<double> omega;               // per element: volume Ω_i (m³)
  std::vector<Mat6> dC;                    // per grain: ΔC in the sample frame (Pa)
  std::vector<std::uint32_t> changed;      // bonds re-formed or failed since the last refresh
  bool stale = true;  // set when bonds were added: everything is recomputed before the next use
};

inline constexpr std::uint32_t no_bond = 0xffffffffu;

// Compression-only contact candidates (docs/model.md §3): a Verlet list of near pairs, rebuilt when any
// element has moved half the skin since the last build.
struct ContactList {
  std::vector<PairCandidate> pairs;   // sorted by (i, j)
  std::vector<std::uint32_t> bond;    // the pair's bond, or no_bond
  std::vector<Vec3> force_j;          // last evaluation: force on j (N)
  BondAdjacency adjacency;            // per-element contact lists, same encoding as bonds
  std::vector<Vec3> x_at_build;
  double skin = 0;
};

// Scratch of the bond-event stage (backend collect_bond_events, then bonds/events.hpp
// apply_bond_events), sized on first use.
struct BondEventScratch {
  std::vector<std::uint32_t> flagged;  // bonds whose criterion was met this step, in id order
  std::vector<std::uint32_t> visit_stamp;    // for the hardening's neighbourhood walks, per bond
  std::vector<std::uint32_t> element_stamp;  // the same, per element
  std::uint32_t stamp = 0;
  std::vector<std::uint32_t> walk;  // the walks' list
};

// Scratch of the rewiring stage (backend collect_rewiring_pairs, then bonds/rewiring.hpp).
struct RewiringScratch {
  std::vector<PairCandidate> new_pairs;  // unbonded pairs within the bonding gap, sorted
};

// The state (elements, bonds, cell, dt, time, step, counters: what a checkpoint saves) is the base.
struct System : State {
  Model model;
  BondAdjacency adjacency;
  // The run's time step as a fraction of the critical step at set-up (dynamics.safety_factor, or a fixed
  // dynamics.timestep over the critical step): rewiring keeps dt at most this fraction of the critical
  // step of the elements its new bonds stiffen (limit_timestep_to_new_bonds); 0 switches that off.
  double dt_fraction = 0;
  StepMeasures measures;
  ManyBodyData manybody;
  ContactList contacts;
  BondEventScratch bond_events;
  RewiringScratch rewiring;
};

}  // namespace demcp
