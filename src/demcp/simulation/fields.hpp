// SPDX-License-Identifier: MIT
// Per-element deformation fields for output (docs/model.md §8): the local cage strain and D²min over each
// element's cage (its bonded neighbours), from reference positions x_ref to current ones x.
#pragma once
#include <vector>

#include "demcp/model/system.hpp"

namespace demcp {

struct ElementFields {
  std::vector<double> d2min;         // against the local best-fit F (m²)
  std::vector<double> d2min_affine;  // against the macroscopic F (m²)
  std::vector<double> green_strain;  // Green–Lagrange strain of the best-fit F, 9 per element (row-major)
  std::vector<double> shear_strain;  // von Mises invariant of the Green–Lagrange strain
  std::vector<double> volumetric_strain;  // tr(E)/3
  std::vector<int> coordination;     // intact bonds
  Mat3 F_macro = Mat3::Identity();   // least-squares fit of all displacements
};

// Each element's cage: the bonds `adj` lists for it (entries 2b + 1 at bond b's j end, as in
// BondAdjacency), bond b joining i[b] to j[b] + shift[b] (shift empty: an open cell).
struct Cages {
  const BondAdjacency& adj;
  const std::vector<std::uint32_t>& i;
  const std::vector<std::uint32_t>& j;
  const std::vector<Vec3>& shift;
};

// The fields over the given cages between two configurations of the same elements (x_ref -> x);
// coordination is left zero. Elements with fewer than 3 or coplanar neighbours get zeros.
ElementFields compute_cage_fields(const Cages& cages, const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x);

// The run's frames: each element's cage is all its bonds (its originally bonded neighbours).
ElementFields compute_element_fields(const System& s, const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x);

}  // namespace demcp
