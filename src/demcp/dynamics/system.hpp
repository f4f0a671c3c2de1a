// SPDX-License-Identifier: MIT
// The System: a Model plus the State it acts on (elements, bonds, cell, clock, counters).
#pragma once
#include <cstdint>
#include <vector>

#include "demcp/core/bonds.hpp"
#include "demcp/core/cell.hpp"
#include "demcp/core/elements.hpp"
#include "demcp/dynamics/model.hpp"

namespace demcp {

struct BondCounters {
  std::uint64_t broken_tension = 0;
  std::uint64_t broken_shear = 0;
  std::uint64_t reformed = 0;
  std::uint64_t failed_permanently = 0;
  std::uint64_t created = 0;  // by rewiring, after assembly
};

// Measurements taken during the force evaluation, for the grips and the quasi-static check.
struct StepMeasures {
  Vec3 grip_force_bottom = Vec3::Zero();  // sum of bond forces on bottom-grip elements (N)
  Vec3 grip_force_top = Vec3::Zero();
  double mean_unbalanced_force = 0;  // over free elements (N)
  double mean_bond_force = 0;        // over intact bonds (N)
};

struct System {
  Model model;
  Elements elements;
  Bonds bonds;
  BondAdjacency adjacency;
  Cell cell;
  double dt = 0;
  double time = 0;
  std::uint64_t step = 0;
  BondCounters counters;
  StepMeasures measures;
  std::vector<std::uint32_t> events;  // scratch: bonds whose criterion was met this step, in id order
  std::vector<std::uint32_t> visit_stamp;  // scratch for neighbourhood walks (hardening), per bond
  std::vector<std::uint32_t> element_stamp;  // the same, per element
  std::uint32_t stamp = 0;
  std::vector<std::uint32_t> walk;  // scratch list for the same walks
};

}  // namespace demcp
