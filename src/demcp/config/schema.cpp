// SPDX-License-Identifier: MIT
#include "demcp/config/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace demcp {

const ParamSpec* find_param(const std::string& key) {
  const auto& table = parameter_table();
  const auto it = std::find_if(table.begin(), table.end(),
                               [&](const ParamSpec& spec) { return spec.key == key; });
  return it == table.end() ? nullptr : &*it;
}

std::string type_name(const ParamSpec& spec) {
  switch (spec.type) {
    case ParamType::boolean: return "boolean";
    case ParamType::integer: return "integer";
    case ParamType::real: return "real";
    case ParamType::string: return "string";
    case ParamType::choice: return "choice";
    case ParamType::real_list:
      return spec.list_length > 0 ? fmt::format("list of {} reals", spec.list_length)
                                  : std::string("list of reals");
  }
  return "?";
}

bool in_range(const ParamSpec& spec, double value) {
  const bool above_min = spec.min_exclusive ? value > spec.min : value >= spec.min;
  const bool below_max = spec.max_exclusive ? value < spec.max : value <= spec.max;
  return above_min && below_max;
}

std::string allowed_range(const ParamSpec& spec) {
  if (spec.type == ParamType::choice) {
    return fmt::format("one of {}", fmt::join(spec.choices, ", "));
  }
  if (spec.type == ParamType::boolean) return "true or false";
  if (spec.type == ParamType::string) return "any";
  const bool has_min = std::isfinite(spec.min);
  const bool has_max = std::isfinite(spec.max);
  if (has_min && has_max) {
    return fmt::format("{}{}, {}{}", spec.min_exclusive ? '(' : '[', spec.min, spec.max,
                       spec.max_exclusive ? ')' : ']');
  }
  if (has_min) return fmt::format("{} {}", spec.min_exclusive ? ">" : ">=", spec.min);
  if (has_max) return fmt::format("{} {}", spec.max_exclusive ? "<" : "<=", spec.max);
  return "any";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // One row of the Levenshtein table at a time.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

std::string closest_key(const std::string& key) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  const auto consider = [&](const std::string& candidate) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  };
  for (const ParamSpec& spec : parameter_table()) {
    consider(spec.key);
    // Group names too, so that a misspelt section ("bond:") is matched to "bonds".
    for (std::size_t dot = spec.key.find('.'); dot != std::string::npos;
         dot = spec.key.find('.', dot + 1)) {
      consider(spec.key.substr(0, dot));
    }
  }
  return best;
}

}  // namespace demcp
