// SPDX-License-Identifier: MIT
// Small hand-built systems shared by the engine tests: a bonded pair, lattices, a 1D chain.
#pragma once
#include <cmath>

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/model/system.hpp"
#include "demcp/packing/packing.hpp"

namespace demcp::fixtures {

inline void set_unit_masses(System& s, double mass = 1.0) {
  for (std::size_t e = 0; e < s.elements.size(); ++e) {
    s.elements.inv_mass[e] = 1.0 / mass;
    s.elements.inv_inertia[e] = 1.0 / (0.4 * mass * s.elements.radius[e] * s.elements.radius[e]);
  }
}

// Sets every bond's force stiffnesses k_n = kn_area·A and k_s = ks_area·A to the given values.
inline void set_force_stiffness(System& s, double kn, double ks) {
  for (std::size_t b = 0; b < s.bonds.size(); ++b) {
    const double area = bond_section(bond_radius(s, b)).area;
    s.bonds.kn[b] = kn / area;
    s.bonds.ks[b] = ks / area;
  }
}

// Two touching spheres of radius R on the x axis, bonded, unit masses, at rest.
inline System bonded_pair(double radius = 0.5) {
  System s;
  s.elements.resize(2);
  s.elements.x[0] = Vec3(0, 0, 0);
  s.elements.x[1] = Vec3(2 * radius, 0, 0);
  s.elements.radius[0] = s.elements.radius[1] = radius;
  s.elements.x_ref = s.elements.x;
  set_unit_masses(s);
  s.model.bond.radius_multiplier = 1.0;
  add_bond(s, 0, 1, {0, 0, 0});
  build_adjacency(s);
  s.dt = 1e-3;
  return s;
}

// A periodic lattice of touching spheres with lattice constant 1, NN bonds (and 2NN if asked),
// unit masses; stiffnesses still to be set.
inline System periodic_lattice(LatticeType type, int cells, bool second_neighbours = false) {
  const double a = 1.0;
  const double radius = a / lattice_constant(type, 1.0);
  Packing p = lattice_packing(type, radius, {cells, cells, cells});
  System s;
  s.cell = p.cell;
  s.elements.resize(p.x.size());
  s.elements.x = p.x;
  s.elements.x_ref = p.x;
  s.elements.radius = p.radius;
  set_unit_masses(s);
  s.model.bond.radius_multiplier = 1.0;
  s.model.bond.gap_tolerance = 1e-6;
  create_bond_network(s);
  if (second_neighbours) {
    const double nn = 2 * radius;
    for (const PairCandidate& c : find_pairs(s.elements.x, 1.0001 * a, s.cell)) {
      const Vec3 branch = s.elements.x[c.j] - s.elements.x[c.i] + s.cell.shift(c.image);
      if (branch.norm() > 1.0001 * nn) add_bond(s, c.i, c.j, c.image);
    }
    build_adjacency(s);
  }
  s.dt = 1e-3;
  return s;
}

}  // namespace demcp::fixtures
