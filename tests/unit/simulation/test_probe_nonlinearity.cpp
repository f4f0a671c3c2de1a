// SPDX-License-Identifier: MIT
// The elastic probe's linearity measure: for a smooth response the even part of σ(±h) is second order
// while the odd part is first order, so their ratio is proportional to h.
#include <gtest/gtest.h>

#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"

namespace demcp {
namespace {

TEST(ProbeNonlinearity, IsProportionalToTheStrain) {
  const Config c = probe_config(default_config({"specimen.size=[2e-3, 2e-3, 2e-3]"}));
  const System s = build_assembly(c).system;
  const double small = affine_nonlinearity(s, 1e-4), large = affine_nonlinearity(s, 1e-3);
  EXPECT_GT(small, 0.0);
  // Third-order terms change the ratio by O(h²) relative: far below 1 % at these strains.
  EXPECT_NEAR(large / small, 10.0, 0.1);
  // At the default strain the probe is linear to far better than the warning's threshold.
  EXPECT_LT(affine_nonlinearity(s, c.get_real("elastic.strain")), 1e-2 * kProbeNonlinearity);
}

}  // namespace
}  // namespace demcp
