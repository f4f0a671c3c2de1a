// SPDX-License-Identifier: MIT
#include "demcp/analysis/curve_metrics.hpp"

#include <limits>
#include <stdexcept>

namespace demcp {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_lengths(std::span<const double> strain, std::span<const double> stress) {
  if (strain.size() != stress.size())
    throw std::invalid_argument("curve metrics: strain and stress arrays differ in length");
}

// Parameter t in [0, 1] where a linear function with values a, b at the segment ends equals level.
double crossing(double a, double b, double level) { return (a - level) / (a - b); }

}  // namespace

UltimatePoint ultimate(std::span<const double> strain, std::span<const double> stress) {
  check_lengths(strain, stress);
  if (stress.empty()) return {nan, nan, 0};
  std::size_t peak = 0;
  for (std::size_t i = 1; i < stress.size(); ++i)
    if (stress[i] > stress[peak]) peak = i;
  return {stress[peak], strain[peak], peak};
}

double youngs_modulus(std::span<const double> strain, std::span<const double> stress,
                      double fit_upto_fraction_of_peak) {
  const UltimatePoint peak = ultimate(strain, stress);
  if (stress.empty()) return nan;
  const double limit = fit_upto_fraction_of_peak * peak.stress;
  std::size_t n = 0;
  while (n < peak.index && stress[n] <= limit) ++n;
  if (n < 3) return nan;
  double mean_e = 0.0, mean_s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mean_e += strain[i];
    mean_s += stress[i];
  }
  mean_e /= static_cast<double>(n);
  mean_s /= static_cast<double>(n);
  // Centred sums: no cancellation from the (possibly large) means.
  double see = 0.0, ses = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    see += (strain[i] - mean_e) * (strain[i] - mean_e);
    ses += (strain[i] - mean_e) * (stress[i] - mean_s);
  }
  return see > 0.0 ? ses / see : nan;
}

std::optional<double> offset_yield(std::span<const double> strain, std::span<const double> stress,
                                   double E, double offset) {
  check_lengths(strain, stress);
  if (!(E > 0.0) || stress.empty()) return std::nullopt;
  // g = σ − E(ε − offset) is positive below the offset line's crossing and changes sign there.
  auto g = [&](std::size_t i) { return stress[i] - E * (strain[i] - offset); };
  if (!(g(0) > 0.0)) return std::nullopt;
  for (std::size_t i = 1; i < stress.size(); ++i) {
    if (g(i) <= 0.0) {
      const double t = crossing(g(i - 1), g(i), 0.0);
      return stress[i - 1] + t * (stress[i] - stress[i - 1]);
    }
  }
  return std::nullopt;
}

std::optional<double> strain_at_fracture(std::span<const double> strain,
                                         std::span<const double> stress, double drop_fraction) {
  const UltimatePoint peak = ultimate(strain, stress);
  if (stress.empty()) return std::nullopt;
  const double level = drop_fraction * peak.stress;
  for (std::size_t i = peak.index + 1; i < stress.size(); ++i) {
    if (stress[i] < level) {
      const double t = crossing(stress[i - 1], stress[i], level);
      return strain[i - 1] + t * (strain[i] - strain[i - 1]);
    }
  }
  return std::nullopt;
}

CurveMetrics compute_curve_metrics(std::span<const double> strain, std::span<const double> stress,
                                   double drop_fraction, double fit_upto_fraction_of_peak,
                                   double offset) {
  const UltimatePoint peak = ultimate(strain, stress);
  CurveMetrics m{};
  m.youngs_modulus = youngs_modulus(strain, stress, fit_upto_fraction_of_peak);
  m.yield_stress = offset_yield(strain, stress, m.youngs_modulus, offset);
  if (m.yield_stress) m.yield_strain = *m.yield_stress / m.youngs_modulus + offset;
  m.ultimate_stress = peak.stress;
  m.strain_at_ultimate = peak.strain;
  m.strain_at_fracture = strain_at_fracture(strain, stress, drop_fraction);
  return m;
}

}  // namespace demcp
