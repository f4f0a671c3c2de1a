// SPDX-License-Identifier: MIT
// Per-element crystal-plasticity state (docs/crystal_plasticity.md), one array per field, indexed by
// element; empty unless plasticity.model is slip. It is history, so checkpoints carry it.
#pragma once
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

inline constexpr int slip_system_count = 12;
using SlipVector = Eigen::Matrix<double, slip_system_count, 1>;

struct SlipState {
  std::vector<Mat3> lattice;         // sample -> crystal rotation g of the element's lattice (passive)
  std::vector<SlipVector> crss;      // slip resistance ξ_α of each system (Pa)
  std::vector<SlipVector> gamma;     // accumulated slip γ_α of each system (signed)
  std::vector<double> plastic_work;  // Σ τ_α Δγ_α V over the run (J), never decreasing

  std::size_t size() const { return lattice.size(); }
};

}  // namespace demcp
