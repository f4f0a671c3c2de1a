// SPDX-License-Identifier: MIT
// From a configuration to a ready System (docs/model.md §2): packing, specimen, grains, bonds, time step.
#pragma once
#include "demcp/config/config.hpp"
#include "demcp/model/system.hpp"
#include "demcp/packing/specimen.hpp"

namespace demcp {

struct Assembly {
  System system;
  SpecimenGeometry geometry;
  int floaters_removed = 0;
  double critical_dt = 0;
  bool timestep_above_critical = false;  // a fixed dynamics.timestep forced past the critical step
};

// The laws and their parameters from the configuration (no geometry).
Model model_from_config(const Config& config);
SpecimenGeometry geometry_from_config(const Config& config);

// Builds the whole assembly; throws InputError for inconsistent keys.
Assembly build_assembly(const Config& config);

// The time step the run starts with, given the assembly's critical step: dynamics.target_timestep
// with density scaling, else a fixed dynamics.timestep, else safety_factor × critical_dt. (Rewiring
// may lower it later: System::dt_fraction.)
double initial_timestep(const Config& config, double critical_dt);

// A path-valued key, resolved relative to the config file that set it (cwd for --set and defaults).
std::string resolve_path(const Config& config, const std::string& key);

// Removes elements with fewer than `min_bonds` bonds, repeatedly, and rebuilds the bond network.
int remove_floaters(System& s, int min_bonds);

}  // namespace demcp
