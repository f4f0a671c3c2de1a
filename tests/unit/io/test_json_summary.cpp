// SPDX-License-Identifier: MIT
// summary.json: numbers read back to the same doubles, quantities that do not exist are null.
#include "demcp/io/json_summary.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numbers>

#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::list_dir;
using test::read_file;
using test::ScratchDir;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(JsonSummary, NumbersRoundTripExactlyAndNonFiniteBecomesNull) {
  ScratchDir dir;
  const auto path = dir / "summary.json";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double youngs = 2.0e11 * std::numbers::pi / 3.0;
  nlohmann::json j;
  j["youngs_modulus_Pa"] = json_number_or_null(youngs);
  j["strain_at_fracture"] = json_number_or_null(nan);
  j["ultimate_stress_Pa"] = json_number_or_null(std::numeric_limits<double>::infinity());
  j["tiny"] = json_number_or_null(std::numeric_limits<double>::denorm_min());
  j["raw_nan"] = nan;  // a NaN stored directly is still written as null
  j["n_bonds"] = 123456789;
  EXPECT_TRUE(j["strain_at_fracture"].is_null());
  write_json_atomically(path, j);

  const std::string text = read_file(path);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n  \"n_bonds\": 123456789"), std::string::npos) << text;  // pretty, 2-space indent
  const auto back = nlohmann::json::parse(text);
  EXPECT_TRUE(same_bits(back["youngs_modulus_Pa"].get<double>(), youngs));
  EXPECT_TRUE(same_bits(back["tiny"].get<double>(), std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(back["strain_at_fracture"].is_null());
  EXPECT_TRUE(back["ultimate_stress_Pa"].is_null());
  EXPECT_TRUE(back["raw_nan"].is_null());
  EXPECT_EQ(back["n_bonds"].get<long long>(), 123456789);
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"summary.json"});
}

}  // namespace
}  // namespace demcp
