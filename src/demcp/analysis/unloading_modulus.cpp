// SPDX-License-Identifier: MIT
#include "demcp/analysis/unloading_modulus.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace demcp {

double unloading_modulus(std::span<const double> strain, std::span<const double> stress) {
  if (strain.size() != stress.size()) throw std::invalid_argument("unloading_modulus: strain and stress differ in length");
  if (strain.empty()) return NAN;
  std::size_t top = 0;
  for (std::size_t k = 1; k < strain.size(); ++k)
    if (strain[k] > strain[top]) top = k;
  const double low = stress.back() + 0.2 * (stress[top] - stress.back());
  // Centred sums: the strains of a branch differ in their fourth digit, raw sums would cancel.
  double n = 0, mean_e = 0, mean_s = 0;
  for (std::size_t k = top; k < strain.size(); ++k)
    if (stress[k] >= low) {
      n += 1;
      mean_e += strain[k];
      mean_s += stress[k];
    }
  if (n < 3) return NAN;
  mean_e /= n;
  mean_s /= n;
  double see = 0, ses = 0;
  for (std::size_t k = top; k < strain.size(); ++k)
    if (stress[k] >= low) {
      see += (strain[k] - mean_e) * (strain[k] - mean_e);
      ses += (strain[k] - mean_e) * (stress[k] - mean_s);
    }
  return see > 0 ? ses / see : NAN;
}

}  // namespace demcp
