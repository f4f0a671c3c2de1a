// SPDX-License-Identifier: MIT
// The parameter table is well formed: one entry per key, valid defaults, keys and groups distinct.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "demcp/config/config.hpp"
#include "demcp/config/schema.hpp"

namespace demcp {
namespace {

TEST(ConfigSchema, EveryKeyIsDeclaredOnce) {
  std::set<std::string> keys;
  for (const ParamSpec& spec : parameter_table()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << "declared twice: " << spec.key;
  }
}

TEST(ConfigSchema, NoKeyIsAlsoASection) {
  // "a.b" as a value and "a.b.c" under it could not both be written in one YAML map.
  for (const ParamSpec& outer : parameter_table()) {
    for (const ParamSpec& inner : parameter_table()) {
      EXPECT_FALSE(inner.key.starts_with(outer.key + "."))
          << outer.key << " is a key and a section of " << inner.key;
    }
  }
}

TEST(ConfigSchema, EntriesAreComplete) {
  for (const ParamSpec& spec : parameter_table()) {
    EXPECT_FALSE(spec.doc.empty()) << spec.key;
    EXPECT_LE(spec.min, spec.max) << spec.key;
    EXPECT_EQ(spec.type == ParamType::choice, !spec.choices.empty()) << spec.key;
    EXPECT_TRUE(spec.list_length == 0 || spec.type == ParamType::real_list) << spec.key;
  }
}

TEST(ConfigSchema, EveryDefaultPassesItsOwnChecks) {
  // Config() parses each default with the same reader as user input and throws on a bad one.
  EXPECT_NO_THROW(Config());
}

TEST(ConfigSchema, KeysScriptsRelyOnExist) {
  // The documented interface names these keys and their choices as a contract.
  ASSERT_NE(find_param("seed"), nullptr);
  ASSERT_NE(find_param("packing.file"), nullptr);
  const ParamSpec* packing = find_param("packing.type");
  ASSERT_NE(packing, nullptr);
  for (const char* type : {"random", "sc", "fcc", "bcc", "file"}) {
    EXPECT_NE(std::find(packing->choices.begin(), packing->choices.end(), type),
              packing->choices.end())
        << type;
  }
}

TEST(ConfigSchema, RangeEndsFollowTheExclusiveFlags) {
  ParamSpec spec{.key = "k", .type = ParamType::real, .min = 0, .max = 1, .min_exclusive = true};
  EXPECT_FALSE(in_range(spec, 0.0));
  EXPECT_TRUE(in_range(spec, 1.0));
  EXPECT_FALSE(in_range(spec, std::nextafter(1.0, 2.0)));
  EXPECT_EQ(allowed_range(spec), "(0, 1]");
  const ParamSpec open{.key = "k", .type = ParamType::real};
  EXPECT_TRUE(in_range(open, -1e300));
  EXPECT_TRUE(in_range(open, 1e300));
}

TEST(ConfigSchema, EditDistanceMatchesHandCounts) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // two substitutions and one insertion
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", "abc"), 0u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), edit_distance("lawn", "flaw"));
}

TEST(ConfigSchema, ClosestKeyFindsKeysAndSections) {
  EXPECT_EQ(closest_key("bonds.modulis"), "bonds.modulus");
  EXPECT_EQ(closest_key("bond"), "bonds");
  EXPECT_EQ(closest_key("loading.velocty"), "loading.velocity");
}

}  // namespace
}  // namespace demcp
