// SPDX-License-Identifier: MIT
// Bond store: one array per field. Bond b joins elements i[b] < j[b]; its branch vector is
// x[j] - x[i] + H * image[b] (the image shift is non-zero only across a periodic boundary).
// Every bond keeps its full history (docs/model.md §3, §5), so a checkpoint of these arrays restarts exactly.
// What follows from other fields is not stored (memory is the limit of large runs, docs/performance.md):
// the bond radius λ̄ min(Ri, Rj), the normal force kn A (|branch_prev| - rest_length) and the torque on j
// (bond_radius, bond_normal_force, torque_on_j in bonds/parallel_bond.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

enum class BondState : std::uint8_t { intact = 0, failed = 1 };

struct Bonds {
  // Topology and geometry at creation.
  std::vector<std::uint32_t> i, j;
  std::vector<std::array<std::int8_t, 3>> image;
  std::vector<double> gap0;          // surface gap when first bonded (m): reference for delta_max
  // Stiffness and strength, set from the bond direction in the crystal frame at (re)formation.
  std::vector<double> kn, ks;        // per-area stiffnesses (Pa/m)
  std::vector<double> tensile_strength, shear_strength;  // σ_c, τ_c (Pa)
  // History.
  std::vector<double> rest_length;   // branch length at the last (re)formation (m)
  std::vector<Vec3> ref_branch;      // branch vector at the last (re)formation (m): the many-body
                                     // term's reference for this bond (docs/model.md §4)
  std::vector<Vec3> branch_prev;     // branch vector at the last evaluation (m)
  std::vector<Vec3> fs;              // shear force on j (N)
  std::vector<double> mt;            // twisting moment on j about n (N m)
  std::vector<Vec3> mb;              // bending moment on j (N m)
  std::vector<Vec3> slip;            // accumulated shear displacement since first bonding (m)
  std::vector<std::uint16_t> times_reformed;
  std::vector<BondState> state;
  // Output of the last evaluation, gathered per element afterwards (no scatter: thread-count independent).
  std::vector<Vec3> force_j;         // force on j (force on i is its negative) (N)
  std::vector<Vec3> torque_i;        // torque on i (the torque on j follows from it, torque_on_j) (N m)
  std::vector<std::uint8_t> failing;  // 0 none, 1 tension, 2 shear: criterion met this step

  std::size_t size() const { return i.size(); }
};

// Totals of bond events over a run (docs/model.md §5).
struct BondCounters {
  std::uint64_t broken_tension = 0;
  std::uint64_t broken_shear = 0;
  std::uint64_t reformed = 0;
  std::uint64_t failed_permanently = 0;
  std::uint64_t created = 0;  // by rewiring, after assembly
};

// Per-element bond lists in compressed-row form: the bonds of element e are
// entries[offset[e] .. offset[e+1]), each encoded as 2*bond + (1 if e is the bond's j end).
struct BondAdjacency {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> entries;
};

}  // namespace demcp
