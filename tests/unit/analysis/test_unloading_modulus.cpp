// SPDX-License-Identifier: MIT
// The unloading modulus on an analytic unload: plastic loading up to the turn, an elastic line of
// slope E down to 15 % of the drop, then a reverse-plastic tail of slope E / 2. The fit window (from
// the largest strain, above 20 % of the drop) holds only samples of the elastic line, on which a
// least-squares line is exact, so the slope is E to round-off; a fit over every sample is 6 % off.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "demcp/analysis/unloading_modulus.hpp"

namespace demcp {
namespace {

constexpr double E = 200e9;           // Pa
constexpr double H = 2e9;             // Pa, hardening slope before the turn
constexpr double eps_top = 0.02;      // largest strain
constexpr double sigma_top = 300e6;   // Pa
constexpr double sigma_end = 30e6;    // Pa, the last sample (unload_to 0.1)
constexpr double sigma_tail = 70e6;   // Pa, the elastic line ends here: 15 % of the drop above the end

struct Branch {
  std::vector<double> strain, stress;
};

Branch analytic_branch() {
  Branch b;
  // Loading on while the grips turn: stress still rising with the hardening slope.
  for (int k = 4; k >= 1; --k) {
    b.strain.push_back(eps_top - 1e-5 * k);
    b.stress.push_back(sigma_top - H * 1e-5 * k);
  }
  // Unloading: the elastic line, then the softer tail, sampled every 7 MPa of stress.
  const double eps_tail = eps_top - (sigma_top - sigma_tail) / E;
  for (double s = sigma_top; s > sigma_end; s -= 7e6) {
    b.stress.push_back(s);
    b.strain.push_back(s >= sigma_tail ? eps_top - (sigma_top - s) / E : eps_tail - 2.0 * (sigma_tail - s) / E);
  }
  b.stress.push_back(sigma_end);
  b.strain.push_back(eps_tail - 2.0 * (sigma_tail - sigma_end) / E);
  return b;
}

TEST(UnloadingModulus, IsTheElasticSlopeOfTheUpperEightyPercent) {
  const Branch b = analytic_branch();
  EXPECT_NEAR(unloading_modulus(b.strain, b.stress), E, 1e-9 * E);
}

TEST(UnloadingModulus, TooFewSamplesOrMismatchedLengths) {
  EXPECT_TRUE(std::isnan(unloading_modulus(std::vector<double>{0.01, 0.009}, std::vector<double>{1e8, 0.5e8})));
  EXPECT_TRUE(std::isnan(unloading_modulus(std::vector<double>{}, std::vector<double>{})));
  EXPECT_THROW(unloading_modulus(std::vector<double>{0.01}, std::vector<double>{1e8, 2e8}), std::invalid_argument);
}

}  // namespace
}  // namespace demcp
