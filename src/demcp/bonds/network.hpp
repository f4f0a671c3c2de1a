// SPDX-License-Identifier: MIT
// Building and maintaining the bond network (docs/model.md §2.4, §4, §5): which pairs are bonded, with which
// stiffness and strength, and the per-element bond lists the force gather walks.
#pragma once
#include <cstdint>
#include <vector>

#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/model/system.hpp"
#include "demcp/neighbor/pair_search.hpp"

namespace demcp {

// Current branch vector of bond b (minimum image for periodic cells).
inline Vec3 bond_branch(const System& s, std::uint32_t b) {
  const Vec3 d = s.elements.x[s.bonds.j[b]] - s.elements.x[s.bonds.i[b]];
  return s.cell.periodic ? Vec3(d + s.cell.shift(s.bonds.image[b])) : d;
}

// Radius R̄ and normal force of bond b (derived, not stored: core/bonds.hpp); zero force once failed.
inline double bond_radius(const System& s, std::uint32_t b) {
  return bond_radius(s.model.bond.radius_multiplier, s.elements.radius[s.bonds.i[b]], s.elements.radius[s.bonds.j[b]]);
}
inline double bond_normal_force(const System& s, std::uint32_t b) {
  const Bonds& B = s.bonds;
  if (B.state[b] != BondState::intact) return 0.0;
  return bond_normal_force(B.kn[b], bond_section(bond_radius(s, b)).area, B.branch_prev[b].norm(), B.rest_length[b]);
}

// Bonds every pair whose surface gap is within the bonding gap; replaces any existing bonds.
void create_bond_network(System& s);

// Centre distance below which a pair may be within the bonding gap (the pair search cutoff).
double bonding_cutoff(const System& s);

// Whether elements i and j, branch vector x_j - x_i apart, are within the bonding gap: surface gap at
// most bonds.gap_tolerance × their mean radius (docs/model.md §2.4; the same test at assembly and rewiring).
bool within_bonding_gap(const System& s, std::uint32_t i, std::uint32_t j, const Vec3& branch);

// The bond joining i < j in any state, from the adjacency, or no_bond.
std::uint32_t find_bond(const System& s, std::uint32_t i, std::uint32_t j);

// Appends a stress-free bond between i < j at the current geometry, its many-body reference the current
// branch; returns its index.
std::uint32_t add_bond(System& s, std::uint32_t i, std::uint32_t j, const std::array<std::int8_t, 3>& image);

// Resets bond b to stress-free at the current geometry (creation and reformation), re-evaluating its
// stiffness from its current direction in the crystal frame of its grains. Its many-body reference is
// set_manybody_reference's (bonds/manybody_reference.hpp).
void reset_bond(System& s, std::uint32_t b);

// Reserves room for n bonds in every bond array (growing by push_back would double the memory).
void reserve_bonds(Bonds& bonds, std::size_t n);

// Recomputes the per-element bond lists; call after bonds are added.
void build_adjacency(System& s);

// The per-element lists of n elements for bonds joining i[b] and j[b], each list in bond-id order.
BondAdjacency bond_adjacency(std::size_t n, const std::vector<std::uint32_t>& i, const std::vector<std::uint32_t>& j);

// Per-area stiffnesses of a bond along lab direction n between elements a and b (docs/model.md §4):
// k̄n = Ē/(Ra+Rb) times the direction factor; at a grain boundary as grains.boundary_bonds says
// (Model::boundary_bonds).
struct BondStiffness {
  double kn, ks;
};
BondStiffness bond_stiffness(const System& s, std::uint32_t a, std::uint32_t b, const Vec3& n_lab);

// Number of intact bonds per element.
std::vector<int> coordination(const System& s);

}  // namespace demcp
