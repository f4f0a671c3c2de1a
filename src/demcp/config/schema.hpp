// SPDX-License-Identifier: MIT
// The parameter schema: every configuration key declared once, with type, SI unit, default,
// allowed range and a sentence of documentation. The YAML reader, the --set
// overrides, the resolved config.yaml and docs/config.md are all driven by this one table.
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace demcp {

enum class ParamType { boolean, integer, real, string, choice, real_list };

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

struct ParamSpec {
  std::string key;                 // dotted path, e.g. "bonds.modulus"
  ParamType type = ParamType::real;
  std::string unit{};              // SI unit, empty when dimensionless
  std::string default_value{};     // as written in YAML ("[4, 4, 4]" for a real_list)
  // Allowed range for integer, real and every real_list element; +-unbounded leaves a side open.
  double min = -unbounded;
  double max = unbounded;
  bool min_exclusive = false;      // true: min itself is not allowed (> min instead of >= min)
  bool max_exclusive = false;      // true: max itself is not allowed (< max instead of <= max)
  int list_length = 0;             // real_list only: required number of elements, 0 = any
  std::vector<std::string> choices{};  // choice only
  std::string doc{};               // one sentence
};

// The table, in the order the resolved config and the docs list it (config/parameters.cpp).
const std::vector<ParamSpec>& parameter_table();

// The entry for `key`, or nullptr when the table has none.
const ParamSpec* find_param(const std::string& key);

// "real", "integer", ... as shown in messages and docs.
std::string type_name(const ParamSpec& spec);

// The allowed values in words, e.g. "> 0", "[0.25, 0.6]", "one of random, sc" ("any" if open).
std::string allowed_range(const ParamSpec& spec);

// True when `value` lies in the spec's range (the min/max flags decide open or closed ends).
bool in_range(const ParamSpec& spec, double value);

// Levenshtein distance, used to suggest the closest known key for a misspelt one.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The known key or group name ("bonds" for the keys bonds.*) closest to `key`.
std::string closest_key(const std::string& key);

}  // namespace demcp
