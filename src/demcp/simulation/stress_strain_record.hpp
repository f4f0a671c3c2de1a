// SPDX-License-Identifier: MIT
// One row of stress_strain.csv by name. The column table is the only place that gives a column's name
// and position: the writer, the resume's reader and the summary all go through it.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace demcp {

struct StressStrainRow {
  double step = 0;
  double time_s = 0;
  double strain = 0;       // extensometer (engineering)
  double grip_strain = 0;  // grip displacement over the initial grip gap
  double stress_Pa = 0;    // grip reaction over the initial gauge area
  double bonds_intact = 0;
  double bonds_broken_total = 0;
  double bonds_reformed_total = 0;
  double kinetic_energy_J = 0;
  double unbalanced_force_ratio = 0;
  double bonds_broken_tension = 0;
  double bonds_broken_shear = 0;
  double bonds_failed_permanently = 0;
  double bonds_created = 0;
  double kinetic_energy_free_J = 0;
  double lateral_strain = 0;  // mean radial strain of the gauge section's surface (loading/tensile.hpp)
};

struct StressStrainColumn {
  const char* name;
  double StressStrainRow::*member;
};

// In file order. A new column goes at the end, so that the old ones keep their positions.
inline constexpr std::array<StressStrainColumn, 16> stress_strain_columns = {{
    {"step", &StressStrainRow::step},
    {"time_s", &StressStrainRow::time_s},
    {"strain", &StressStrainRow::strain},
    {"grip_strain", &StressStrainRow::grip_strain},
    {"stress_Pa", &StressStrainRow::stress_Pa},
    {"bonds_intact", &StressStrainRow::bonds_intact},
    {"bonds_broken_total", &StressStrainRow::bonds_broken_total},
    {"bonds_reformed_total", &StressStrainRow::bonds_reformed_total},
    {"kinetic_energy_J", &StressStrainRow::kinetic_energy_J},
    {"unbalanced_force_ratio", &StressStrainRow::unbalanced_force_ratio},
    {"bonds_broken_tension", &StressStrainRow::bonds_broken_tension},
    {"bonds_broken_shear", &StressStrainRow::bonds_broken_shear},
    {"bonds_failed_permanently", &StressStrainRow::bonds_failed_permanently},
    {"bonds_created", &StressStrainRow::bonds_created},
    {"kinetic_energy_free_J", &StressStrainRow::kinetic_energy_free_J},
    {"lateral_strain", &StressStrainRow::lateral_strain},
}};

using StressStrainValues = std::array<double, stress_strain_columns.size()>;

// The header's names, in file order.
std::vector<std::string> stress_strain_header();
// The row's values in file order, and back (values must hold one per column).
StressStrainValues values_of(const StressStrainRow& row);
StressStrainRow row_of(std::span<const double> values);

}  // namespace demcp
