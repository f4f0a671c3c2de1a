// SPDX-License-Identifier: MIT
#include "demcp/analysis/curve_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demcp {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The elastic fit's window stays below this fraction of the offset yield.
constexpr double yield_window_fraction = 0.5;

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

double youngs_modulus_below(std::span<const double> strain, std::span<const double> stress, double limit,
                            std::size_t first) {
  check_lengths(strain, stress);
  const UltimatePoint peak = ultimate(strain, stress);
  if (stress.empty()) return nan;
  std::size_t end = first;
  while (end < peak.index && stress[end] <= limit) ++end;
  if (end < first + 3) return nan;
  const auto n = static_cast<double>(end - first);
  double mean_e = 0.0, mean_s = 0.0;
  for (std::size_t i = first; i < end; ++i) {
    mean_e += strain[i];
    mean_s += stress[i];
  }
  mean_e /= n;
  mean_s /= n;
  // Centred sums: no cancellation from the (possibly large) means.
  double see = 0.0, ses = 0.0;
  for (std::size_t i = first; i < end; ++i) {
    see += (strain[i] - mean_e) * (strain[i] - mean_e);
    ses += (strain[i] - mean_e) * (stress[i] - mean_s);
  }
  return see > 0.0 ? ses / see : nan;
}

double youngs_modulus(std::span<const double> strain, std::span<const double> stress,
                      double fit_upto_fraction_of_peak) {
  return youngs_modulus_below(strain, stress, fit_upto_fraction_of_peak * ultimate(strain, stress).stress);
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
                                   double offset, std::size_t fit_from) {
  const UltimatePoint peak = ultimate(strain, stress);
  CurveMetrics m{};
  // A curve that hardens far past its yield (peak several times the yield stress) puts
  // fraction × peak in the plastic range, and that fit gives a slope far below the elastic one. So the
  // window also stays below half the offset yield of the last fit (well inside the linear part),
  // refitted until the window stops changing. The iterations are capped for safety.
  const double peak_limit = fit_upto_fraction_of_peak * peak.stress;
  double limit = peak_limit;
  m.youngs_modulus = youngs_modulus_below(strain, stress, limit, fit_from);
  m.yield_stress = offset_yield(strain, stress, m.youngs_modulus, offset);
  // No offset yield at all: either the curve never yields (it breaks first), or the window reached so
  // far into a linear hardening range that the fitted slope is at or below the hardening slope. Only
  // the second makes the slope jump when the window is halved (a metal's E/H is about 100; the
  // curvature of an elastic start changes the slope by tens of per cent), so halve while it doubles.
  for (int k = 0; k < 32 && !m.yield_stress; ++k) {
    const double E = youngs_modulus_below(strain, stress, 0.5 * limit, fit_from);
    if (!(E > 2 * m.youngs_modulus)) break;  // also when too few samples are left (NaN)
    limit *= 0.5;
    m.youngs_modulus = E;
    m.yield_stress = offset_yield(strain, stress, E, offset);
  }
  for (int k = 0; k < 32 && m.yield_stress; ++k) {
    const double next = std::min(peak_limit, yield_window_fraction * *m.yield_stress);
    if (next == limit) break;
    const double E = youngs_modulus_below(strain, stress, next, fit_from);
    if (std::isnan(E)) break;  // too few samples below it: keep the last fit
    limit = next;
    m.youngs_modulus = E;
    m.yield_stress = offset_yield(strain, stress, E, offset);
  }
  if (m.yield_stress) m.yield_strain = *m.yield_stress / m.youngs_modulus + offset;
  m.ultimate_stress = peak.stress;
  m.strain_at_ultimate = peak.strain;
  m.strain_at_fracture = strain_at_fracture(strain, stress, drop_fraction);
  return m;
}

}  // namespace demcp
