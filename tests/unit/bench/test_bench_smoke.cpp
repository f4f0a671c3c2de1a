// SPDX-License-Identifier: MIT
// Structural facts of the standard benchmark problem (no timing assertions: the machine is shared).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "demcp/bonds/network.hpp"
#include "demcp/simulation/bench.hpp"

namespace demcp {
namespace {

class BenchSmoke : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    BenchOptions o;
    o.elements = 2000;
    o.steps = 5;
    o.threads = 1;
    result_ = run_bench(o);
  }
  static BenchResult result_;
};
BenchResult BenchSmoke::result_{};

TEST_F(BenchSmoke, ElementCountNearRequest) {
  // The packing box is sized so the carved box holds the requested count at porosity 0.36; carving
  // whole spheres and dropping floaters leave it within a few per cent.
  EXPECT_NEAR(static_cast<double>(result_.elements), 2000.0, 0.1 * 2000.0);
}

TEST(BenchProblem, CoordinationOfDenseRandomPacking) {
  // Interior elements (farther than 2 r_max from every face) of a dense random packing: a jammed
  // frictionless packing is isostatic, Z = 6 at contact, and the 10 % gap tolerance adds the
  // near-contacts of the g(r) peak (Donev et al. 2005: Z(h) ≈ 6 + 11 √h, h = 0.05 gives ≈ 8.5).
  const BenchProblem p = make_bench_problem(2000, 1);
  const System& s = p.system;
  const std::vector<int> z = coordination(s);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& x : s.elements.x) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double margin = 2.0 * 2.5e-4;
  double sum = 0;
  int interior = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const Vec3& x = s.elements.x[k];
    if ((x - lo).minCoeff() > margin && (hi - x).minCoeff() > margin) {
      sum += z[k];
      ++interior;
    }
  }
  ASSERT_GT(interior, 100);
  const double z_interior = sum / interior;
  EXPECT_GE(z_interior, 6.0);
  EXPECT_LE(z_interior, 10.0);
  // Each bond joins two elements, so bonds per element is half the mean Z. Surface elements miss the
  // bonds across the free faces (about half of theirs), so the specimen's mean lies between half the
  // interior value and the interior value: Z between 4 and Z_interior.
  const double per_element = static_cast<double>(s.bonds.size()) / static_cast<double>(s.elements.size());
  EXPECT_LT(per_element, 0.5 * z_interior);
  EXPECT_GT(per_element, 0.5 * 4.0);
}

TEST_F(BenchSmoke, ThroughputPositiveAndFinite) {
  EXPECT_EQ(result_.steps, 5);
  EXPECT_GT(result_.wall_s, 0.0);
  EXPECT_TRUE(std::isfinite(result_.particle_steps_per_s));
  EXPECT_GT(result_.particle_steps_per_s, 0.0);
  EXPECT_GT(result_.setup_s, 0.0);
}

TEST_F(BenchSmoke, MemoryAtLeastTheStoredFields) {
  // Each element stores 6 Vec3 and 3 doubles (168 B) at least, each bond 2 ids and 7 Vec3 (176 B).
  const double floor = 168.0 + 176.0 * static_cast<double>(result_.bonds) / static_cast<double>(result_.elements);
  EXPECT_GE(result_.bytes_per_element, floor);
}

TEST_F(BenchSmoke, JsonHasEveryKey) {
  const nlohmann::json j = nlohmann::json::parse(bench_json(result_));
  for (const char* key : {"particle_steps_per_s", "elements", "bonds", "steps", "threads", "wall_s",
                          "bytes_per_element", "setup_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["elements"].get<std::size_t>(), result_.elements);
  EXPECT_DOUBLE_EQ(j["particle_steps_per_s"].get<double>(), result_.particle_steps_per_s);
}

TEST_F(BenchSmoke, TextEndsWithThroughputLine) {
  const std::string text = bench_text(result_);
  const std::string last = text.substr(text.find_last_of('\n') + 1);
  ASSERT_EQ(last.rfind("particle_steps_per_s=", 0), 0u) << last;
  EXPECT_NEAR(std::stod(last.substr(21)), result_.particle_steps_per_s, 1e-5 * result_.particle_steps_per_s);
}

}  // namespace
}  // namespace demcp
