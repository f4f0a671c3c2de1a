// SPDX-License-Identifier: MIT
// Metrics of an engineering stress–strain curve from a tensile test (docs/model.md §8;
// summary.json keys youngs_modulus_Pa, yield_stress_0p2_Pa, ultimate_stress_Pa, strain_at_ultimate,
// strain_at_fracture). Strain is dimensionless, stress in Pa; samples in loading order.
// All functions throw std::invalid_argument when strain and stress differ in length.
#pragma once
#include <cstddef>
#include <optional>
#include <span>

namespace demcp {

struct UltimatePoint {
  double stress;  // peak stress (Pa); NaN for an empty curve
  double strain;  // strain at the first sample reaching it
  std::size_t index;
};

struct CurveMetrics {
  double youngs_modulus;                     // Pa; NaN when the fit window has < 3 samples
  std::optional<double> yield_stress;        // offset yield (Pa)
  std::optional<double> yield_strain;        // strain at the offset-yield point
  double ultimate_stress;                    // Pa
  double strain_at_ultimate;
  std::optional<double> strain_at_fracture;  // nullopt if the stress never drops far enough
};

// Peak stress and where it is first reached.
UltimatePoint ultimate(std::span<const double> strain, std::span<const double> stress);

// Least-squares slope of a line with free intercept through the initial samples: from the first
// sample on, while the sample is before the peak and stress ≤ fraction × peak stress.
// NaN when fewer than 3 samples qualify.
double youngs_modulus(std::span<const double> strain, std::span<const double> stress,
                      double fit_upto_fraction_of_peak = 0.3);
// The same with the window given as a stress: samples before the peak with stress ≤ limit (Pa),
// from sample `first` on (the samples before it are not elastic loading: a start-up ramp).
double youngs_modulus_below(std::span<const double> strain, std::span<const double> stress, double limit,
                            std::size_t first = 0);

// Stress at the first crossing of the curve with the offset line σ = E(ε − offset), linearly
// interpolated between the two samples around it; nullopt if there is none or E is not > 0.
// The crossing lies on the offset line, so its strain is yield_stress/E + offset.
std::optional<double> offset_yield(std::span<const double> strain, std::span<const double> stress,
                                   double E, double offset = 0.002);

// First strain after the peak where stress < drop_fraction × peak stress (0 < drop_fraction < 1),
// linearly interpolated to the level drop_fraction × peak; nullopt if it never falls that low.
std::optional<double> strain_at_fracture(std::span<const double> strain,
                                         std::span<const double> stress, double drop_fraction);

// All metrics. Young's modulus is youngs_modulus's fit, its window also kept below half the 0.2 %
// offset yield that the fit implies (refitted until stable; without an offset yield, halved while
// that doubles the slope), so that a curve hardening far past its yield is fitted on its elastic part.
// The fit starts at sample `fit_from`: a tensile run's first record after its start-up ramp, where
// the grips move at their full speed (during the ramp the stress leads or lags the strain by the
// inertia of the accelerating specimen, and its slope is not E). E is NaN when fewer than 3 samples
// from there on lie in the window: a run that ends in its ramp, or one whose stress at the end of
// the ramp is already past the window, has no E.
CurveMetrics compute_curve_metrics(std::span<const double> strain, std::span<const double> stress,
                                   double drop_fraction, double fit_upto_fraction_of_peak = 0.3,
                                   double offset = 0.002, std::size_t fit_from = 0);

}  // namespace demcp
