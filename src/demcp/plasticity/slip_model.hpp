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
  int smoothing_passes = 0;      // p: passes of the neighbourhood smoothing (slip_stage)
};

// Derived data and scratch of the slip stage, sized at set-up (no allocation in the step).
struct SlipData {
  SchmidBasis basis;            // schmid_basis of the lattice
  SlipMatrix hardening;         // hardening_matrix of the lattice
  std::vector<double> volume;   // per element: its volume V_e (m³)
  std::vector<Mat3> dLp;        // per element: smoothed ΔL_p of the last step, sample frame
  std::vector<Mat3> stress;     // per element, scratch: the driving stress Sᵖσ (Pa)
  std::vector<Mat3> smoothed;   // per element, scratch: one smoothing pass's result
  std::vector<double> bond_weight;  // per element: w_e = ½ V_e / z_e, z_e its intact bonds (m³)
  std::vector<double> shear;    // per element, scratch: effective shear modulus μ_e (Pa)
  std::vector<Vec3> spin;       // per element, scratch: its neighbourhood's spin over the step (rad)
};

}  // namespace demcp
