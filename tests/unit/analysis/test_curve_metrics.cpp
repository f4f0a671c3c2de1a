// SPDX-License-Identifier: MIT
// Curve metrics (docs/model.md §8) on an analytic bilinear tensile curve with a linear drop: every
// metric has a closed form, and linear interpolation is exact on the linear pieces it uses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "demcp/analysis/curve_metrics.hpp"

namespace demcp {
namespace {

constexpr double E = 200e9;          // Pa
constexpr double eps_kink = 0.001;   // end of the elastic line
constexpr double H = 2e9;            // hardening slope (Pa)
constexpr double eps_peak = 0.08;
constexpr double eps_zero = 0.09;    // stress reaches zero here and stays there
constexpr double sigma_kink = E * eps_kink;
constexpr double sigma_peak = sigma_kink + H * (eps_peak - eps_kink);

double bilinear(double eps) {
  if (eps <= eps_kink) return E * eps;
  if (eps <= eps_peak) return sigma_kink + H * (eps - eps_kink);
  if (eps <= eps_zero) return sigma_peak * (eps_zero - eps) / (eps_zero - eps_peak);
  return 0.0;
}

struct Curve {
  std::vector<double> strain, stress;
};

// Irregular sampling (spacing 0.5–1.5e-5) with the peak strain itself sampled, as a recorded
// test contains its own maximum. The sample spacing never lines up with the crossings.
Curve sample(double (*law)(double)) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> step(0.5e-5, 1.5e-5);
  Curve c;
  bool peak_done = false;
  for (double eps = 0.0; eps < 0.095; eps += step(rng)) {
    if (!peak_done && eps > eps_peak) {
      c.strain.push_back(eps_peak);
      c.stress.push_back(law(eps_peak));
      peak_done = true;
    }
    c.strain.push_back(eps);
    c.stress.push_back(law(eps));
  }
  return c;
}

TEST(CurveMetrics, BilinearCurveRecoversAllMetrics) {
  const Curve c = sample(bilinear);
  const CurveMetrics m = compute_curve_metrics(c.strain, c.stress, 0.5);
  // Fit window σ ≤ 0.3σ_peak lies on the elastic line: exact up to round-off.
  EXPECT_NEAR(m.youngs_modulus, E, 1e-9 * E);
  // Offset line σ = E(ε − 0.002) meets the hardening line σ_k + H(ε − ε_k) at
  // ε* = (σ_k − Hε_k + 0.002E)/(E − H), far from the kink, so both neighbours are on that line.
  const double eps_y = (sigma_kink - H * eps_kink + 0.002 * E) / (E - H);
  const double sigma_y = E * (eps_y - 0.002);
  ASSERT_TRUE(m.yield_stress.has_value());
  EXPECT_NEAR(*m.yield_stress, sigma_y, 1e-9 * sigma_y);
  ASSERT_TRUE(m.yield_strain.has_value());
  EXPECT_NEAR(*m.yield_strain, eps_y, 1e-9 * eps_y);
  EXPECT_NEAR(m.ultimate_stress, sigma_peak, 1e-12 * sigma_peak);
  EXPECT_DOUBLE_EQ(m.strain_at_ultimate, eps_peak);
  // Half the peak on the linear drop: ε = ε_p + ½(ε_0 − ε_p).
  ASSERT_TRUE(m.strain_at_fracture.has_value());
  EXPECT_NEAR(*m.strain_at_fracture, eps_peak + 0.5 * (eps_zero - eps_peak), 1e-9 * eps_zero);
}

TEST(CurveMetrics, CurveHardeningFarPastItsYieldIsFittedOnItsElasticLine) {
  // Elastic to 240 MPa at 0.12 %, then hardening at 2 GPa to 45 % (peak 1 138 MPa): 0.3 × peak lies
  // in the plastic range, so the one-pass fit mixes plastic samples in; the metrics refit below half
  // the offset yield, on the elastic line alone.
  constexpr double kink = 0.0012, slope = 2e9, end = 0.45;
  Curve c;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(0.5e-5, 1.5e-5);
  for (double eps = 0.0; eps < end; eps += step(rng)) {
    c.strain.push_back(eps);
    c.stress.push_back(eps <= kink ? E * eps : E * kink + slope * (eps - kink));
  }
  EXPECT_LT(youngs_modulus(c.strain, c.stress, 0.3), 0.5 * E);
  const CurveMetrics m = compute_curve_metrics(c.strain, c.stress, 0.5);
  EXPECT_NEAR(m.youngs_modulus, E, 1e-9 * E);
  const double eps_y = (E * kink - slope * kink + 0.002 * E) / (E - slope);
  ASSERT_TRUE(m.yield_stress.has_value());
  EXPECT_NEAR(*m.yield_stress, E * (eps_y - 0.002), 1e-9 * E * eps_y);
}

TEST(CurveMetrics, FractureLevelFollowsDropFraction) {
  const Curve c = sample(bilinear);
  for (double f : {0.9, 0.2, 0.05}) {
    const auto eps_f = strain_at_fracture(c.strain, c.stress, f);
    ASSERT_TRUE(eps_f.has_value());
    EXPECT_NEAR(*eps_f, eps_peak + (1 - f) * (eps_zero - eps_peak), 1e-9 * eps_zero);
  }
  // The drop ends at zero stress, never below it.
  EXPECT_FALSE(strain_at_fracture(c.strain, c.stress, 0.0).has_value());
}

// A curve that hardens to the end has no fracture; a purely elastic one has no offset yield.
TEST(CurveMetrics, NoFractureAndNoYieldWhenAbsent) {
  const Curve hardening = sample([](double eps) {
    return eps <= eps_kink ? E * eps : sigma_kink + H * (eps - eps_kink);
  });
  EXPECT_FALSE(strain_at_fracture(hardening.strain, hardening.stress, 0.5).has_value());
  const Curve elastic = sample([](double eps) { return E * eps; });
  EXPECT_FALSE(offset_yield(elastic.strain, elastic.stress, E).has_value());
  EXPECT_FALSE(offset_yield(elastic.strain, elastic.stress, std::nan("")).has_value());
}

// The fitted line has a free intercept: a preload σ_0 does not bias the slope.
TEST(CurveMetrics, ModulusIgnoresPreload) {
  const Curve c = sample([](double eps) { return 5e6 + bilinear(eps); });
  EXPECT_NEAR(youngs_modulus(c.strain, c.stress), E, 1e-9 * E);
}

// Only the initial part counts: a fit window reaching into the hardening branch would bias E low,
// and a window with fewer than 3 samples gives NaN.
TEST(CurveMetrics, ModulusWindow) {
  const Curve c = sample(bilinear);
  EXPECT_LT(youngs_modulus(c.strain, c.stress, 0.9), 0.5 * E);
  const std::vector<double> strain = {0.0, 0.0005, 0.001, 0.01, 0.02};
  std::vector<double> stress;
  for (double e : strain) stress.push_back(bilinear(e));
  EXPECT_TRUE(std::isnan(youngs_modulus(strain, stress, 0.3)));
  const std::vector<double> two = {0.0, 1e-4};
  EXPECT_TRUE(std::isnan(youngs_modulus(two, two)));
}

// A tensile test whose grips accelerate over a half-cosine ramp of duration T (loading/tensile.hpp):
// strain ε(t) = ε̇ (t/2 − T/(2π) sin(πt/T)) during the ramp, ε(T) + ε̇ (t − T) after it; the stress
// carries the inertia of the accelerating specimen, σ = Eε + σ_a sin(πt/T) during the ramp (the
// acceleration's profile), then Eε up to a kink and a hardening line. After the ramp the curve is the
// elastic line: E is fitted there exactly, the fit over the ramp is far off, and a test that ends in
// its ramp has no E.
struct RampedCurve {
  std::vector<double> time, strain, stress;
  std::size_t after_ramp = 0;  // first sample with t >= T
};
// Samples every 1e-7 s up to sample `last`; the ramp ends at sample 100.
RampedCurve ramped_curve(int last) {
  constexpr int ramp_samples = 100;
  constexpr double dt = 1e-7, T = ramp_samples * dt, rate = 100.0, sigma_a = 60e6, kink = 2e-3;  // s, s, 1/s, Pa
  RampedCurve c;
  for (int k = 0; k <= last; ++k) {
    const double t = k * dt;
    const bool ramp = k < ramp_samples;
    const double eps = ramp ? rate * (0.5 * t - T / (2 * M_PI) * std::sin(M_PI * t / T)) : rate * (t - 0.5 * T);
    const double elastic = eps <= kink ? E * eps : E * kink + H * (eps - kink);
    c.time.push_back(t);
    c.strain.push_back(eps);
    c.stress.push_back(elastic + (ramp ? sigma_a * std::sin(M_PI * t / T) : 0.0));
    if (ramp) c.after_ramp = c.time.size();
  }
  return c;
}

TEST(CurveMetrics, ModulusIsFittedAfterTheStartUpRamp) {
  const RampedCurve c = ramped_curve(2000);  // to 2 % strain
  ASSERT_GT(c.after_ramp, 0u);
  const CurveMetrics m = compute_curve_metrics(c.strain, c.stress, 0.5, 0.3, 0.002, c.after_ramp);
  EXPECT_NEAR(m.youngs_modulus, E, 1e-9 * E);
  // Offset line E(ε − 0.002) meets the hardening line σ_k + H(ε − ε_k) at ε* (as in the bilinear case).
  const double eps_y = (E * 2e-3 - H * 2e-3 + 0.002 * E) / (E - H);
  ASSERT_TRUE(m.yield_stress.has_value());
  EXPECT_NEAR(*m.yield_stress, E * (eps_y - 0.002), 1e-6 * E * eps_y);
  // From the first sample, the ramp's inertia is in the fit: E off by far more than round-off
  // (measured: 0.68 E).
  const CurveMetrics from_start = compute_curve_metrics(c.strain, c.stress, 0.5);
  EXPECT_GT(std::abs(from_start.youngs_modulus / E - 1), 0.1);
}

TEST(CurveMetrics, RunEndingInItsRampHasNoModulus) {
  const RampedCurve c = ramped_curve(80);  // stops before the ramp ends
  ASSERT_EQ(c.after_ramp, c.time.size());
  const CurveMetrics m = compute_curve_metrics(c.strain, c.stress, 0.5, 0.3, 0.002, c.after_ramp);
  EXPECT_TRUE(std::isnan(m.youngs_modulus));
  EXPECT_FALSE(m.yield_stress.has_value());
  EXPECT_GT(m.ultimate_stress, 0.0);  // the other metrics stay
  // Two samples after the ramp are not a fit either.
  const RampedCurve two = ramped_curve(101);
  ASSERT_EQ(two.time.size(), two.after_ramp + 2);
  const CurveMetrics short_fit = compute_curve_metrics(two.strain, two.stress, 0.5, 0.3, 0.002, two.after_ramp);
  EXPECT_TRUE(std::isnan(short_fit.youngs_modulus));
}

TEST(CurveMetrics, MismatchedLengthsThrow) {
  const std::vector<double> a = {0.0, 1.0, 2.0}, b = {0.0, 1.0};
  EXPECT_THROW(compute_curve_metrics(a, b, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace demcp
