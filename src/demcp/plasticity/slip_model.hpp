// SPDX-License-Identifier: MIT
// What the crystal plasticity of the elements is (plasticity.* keys): off (the paper's bond model)
// or the phenopowerlaw on the slip systems of a cubic lattice (docs/crystal_plasticity.md).
#pragma once
#include "demcp/plasticity/slip_update.hpp"

namespace demcp {

// A run's values come from the plasticity.* keys (model/model.hpp: the table's defaults).
struct SlipModel {
  bool enabled = false;  // plasticity.model: slip
  Lattice lattice = Lattice::fcc;
  SlipLaw law;
  double latent_ratio = 1;       // q of the hardening matrix
  double nonlocal_fraction = 0;  // β: share of the neighbourhood's stress in the resolved stress
};

// Derived data and scratch of the slip stage, sized at set-up (no allocation in the step).
struct SlipData {
  SchmidBasis basis;            // schmid_basis of the lattice
  SlipMatrix hardening;         // hardening_matrix of the lattice
  std::vector<double> volume;   // per element: its volume V_e (m³)
  std::vector<Mat3> dLp;        // per element: ΔL_p of the last step, sample frame
  std::vector<Mat3> stress_v;   // per element, scratch: its bonds' Love–Weber stress × V_e (N m)
  std::vector<double> shear;    // per element, scratch: effective shear modulus μ_e (Pa)
  std::vector<Vec3> spin;       // per element, scratch: its neighbourhood's spin over the step (rad)
};

}  // namespace demcp
