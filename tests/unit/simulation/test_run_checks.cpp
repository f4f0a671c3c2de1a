// SPDX-License-Identifier: MIT
// The run's checks (simulation/run_checks.hpp): each problem warned about once, the summary fields,
// and the state carried through a checkpoint.
#include <gtest/gtest.h>

#include <sstream>

#include "demcp/simulation/run_checks.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

// A chain of five unit spheres along x, 0-1-2-3-4, bonded in order.
System chain() {
  System s;
  s.elements.resize(5);
  for (std::size_t e = 0; e < 5; ++e) s.elements.x[e] = Vec3(2.0 * static_cast<double>(e), 0, 0);
  s.elements.x_ref = s.elements.x;
  for (std::uint32_t e = 0; e + 1 < 5; ++e) {
    s.bonds.i.push_back(e);
    s.bonds.j.push_back(e + 1);
    s.bonds.state.push_back(BondState::intact);
  }
  return s;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(RunChecks, QuasiStaticRatioWarnsOnceAfterTheRampAndCountsEveryRecordAbove) {
  System s = chain();
  RunChecks checks(s, {.quasi_static_limit = 0.05, .escape_margin = 0.5, .quasi_static_from = 1.0});
  std::ostringstream warn;
  s.time = 0.5;  // still in the ramp: not checked
  checks.at_record(s, 0.9, warn);
  EXPECT_EQ(warn.str(), "");
  for (double ratio : {0.01, 0.06, 0.2, 0.04, 0.07}) {
    s.time += 1.0;
    ++s.step;
    checks.at_record(s, ratio, warn);
  }
  EXPECT_EQ(lines(warn.str()), 1u) << warn.str();
  EXPECT_NE(warn.str().find("checks.quasi_static_limit"), std::string::npos);
  nlohmann::json j;
  checks.add_to_summary(j);
  EXPECT_EQ(j["quasi_static_exceeded_records"], 3);
  EXPECT_EQ(j["quasi_static_first_exceeded_step"], 2);
  EXPECT_EQ(j["quasi_static_ratio_max"], 0.2);
  EXPECT_EQ(j["warnings"].size(), 1u);
}

TEST(RunChecks, SeparationAndEscapeAreWarnedOnceWithTheirCounts) {
  System s = chain();  // box [0, 8] × 0 × 0: margin 0.5 × 8 = 4
  RunChecks checks(s, {.quasi_static_limit = 1.0, .escape_margin = 0.5, .quasi_static_from = 0});
  std::ostringstream warn;
  checks.at_record(s, 0, warn);
  EXPECT_EQ(warn.str(), "");
  s.step = 10;
  s.bonds.state[1] = BondState::failed;  // 0-1 | 2-3-4
  checks.at_record(s, 0, warn);
  EXPECT_NE(warn.str().find("step 10: the specimen separated into 2 pieces"), std::string::npos) << warn.str();
  s.step = 20;
  s.bonds.state[3] = BondState::failed;  // 0-1 | 2-3 | 4
  s.elements.x[4] = Vec3(12.5, 0, 0);    // 4.5 beyond the box's +x face
  checks.at_record(s, 0, warn);
  EXPECT_EQ(lines(warn.str()), 2u) << warn.str();
  EXPECT_NE(warn.str().find("step 20: 1 free element(s) left the domain"), std::string::npos) << warn.str();
  nlohmann::json j;
  checks.add_to_summary(j);
  EXPECT_EQ(j["pieces"], 2);
  EXPECT_EQ(j["free_elements"], 1);
  EXPECT_EQ(j["largest_piece_elements"], 2);
  EXPECT_EQ(j["separation_step"], 10);
  EXPECT_EQ(j["elements_escaped"], 1);
  EXPECT_EQ(j["escape_first_step"], 20);
  EXPECT_TRUE(j["quasi_static_first_exceeded_step"].is_null());
}

TEST(RunChecks, StateSurvivesACheckpoint) {
  System s = chain();
  const RunCheckSettings settings{.quasi_static_limit = 0.05, .escape_margin = 0.5, .quasi_static_from = 0};
  RunChecks first(s, settings);
  std::ostringstream warn;
  s.bonds.state[2] = BondState::failed;
  first.at_record(s, 0.3, warn);
  RunChecks resumed(s, settings);
  resumed.restore(first.save(), "test");
  // Further records warn about nothing already reported, in either.
  std::ostringstream after_first, after_resumed;
  first.at_record(s, 0.4, after_first);
  resumed.at_record(s, 0.4, after_resumed);
  EXPECT_EQ(after_first.str(), "");
  EXPECT_EQ(after_resumed.str(), "");
  nlohmann::json a, b;
  first.add_to_summary(a);
  resumed.add_to_summary(b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(resumed.restore("{\"ratio_max\": 1}", "test"), InputError);
  EXPECT_THROW(resumed.restore("not json", "test"), InputError);
}

}  // namespace
}  // namespace demcp
