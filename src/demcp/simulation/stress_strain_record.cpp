// SPDX-License-Identifier: MIT
#include "demcp/simulation/stress_strain_record.hpp"

#include <stdexcept>

namespace demcp {

std::vector<std::string> stress_strain_header() {
  std::vector<std::string> names;
  for (const StressStrainColumn& c : stress_strain_columns) names.emplace_back(c.name);
  return names;
}

StressStrainValues values_of(const StressStrainRow& row) {
  StressStrainValues v{};
  for (std::size_t k = 0; k < stress_strain_columns.size(); ++k) v[k] = row.*stress_strain_columns[k].member;
  return v;
}

StressStrainRow row_of(std::span<const double> values) {
  if (values.size() != stress_strain_columns.size())
    throw std::invalid_argument("row_of: " + std::to_string(values.size()) + " values, not " +
                                std::to_string(stress_strain_columns.size()));
  StressStrainRow row;
  for (std::size_t k = 0; k < stress_strain_columns.size(); ++k) row.*stress_strain_columns[k].member = values[k];
  return row;
}

}  // namespace demcp
