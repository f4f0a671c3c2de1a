// SPDX-License-Identifier: MIT
// Per-element deformation fields for output (MODEL.md §8): the local cage strain and D²min over each
// element's originally bonded neighbours, from the reference positions x_ref to the current ones.
#pragma once
#include <vector>

#include "demcp/dynamics/system.hpp"

namespace demcp {

struct ElementFields {
  std::vector<double> d2min;         // against the local best-fit F (m²)
  std::vector<double> d2min_affine;  // against the macroscopic F (m²)
  std::vector<double> shear_strain;  // von Mises invariant of the Green–Lagrange strain
  std::vector<double> volumetric_strain;  // tr(E)/3
  std::vector<int> coordination;     // intact bonds
  Mat3 F_macro = Mat3::Identity();   // least-squares fit of all displacements
};

// Computes the fields between two configurations of the same elements (x_ref -> x).
ElementFields compute_element_fields(const System& s, const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x);

}  // namespace demcp
