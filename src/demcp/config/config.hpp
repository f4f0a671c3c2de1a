// SPDX-License-Identifier: MIT
// The resolved run configuration: every key of the schema table (config/schema.hpp) with a typed
// value, defaults filled in, and where each value came from so that errors point at the input line.
// Reading YAML, --set overrides and writing the resolved config.yaml live here; laws read typed
// parameter structs built from a Config, never YAML nodes (the parameter table is the one source of keys).
#pragma once
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "demcp/config/schema.hpp"

namespace demcp {

namespace detail {
class ConfigReader;
using ConfigValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;
}  // namespace detail

// Where a value was set: a YAML file position (1-based line and column), a --set argument, or
// nothing at all for a table default.
struct Origin {
  std::string source;  // file path, "--set KEY=VALUE", or empty for the default
  int line = 0;        // 0 when the source has no position
  int column = 0;
  // "file.yaml:3:5", "--set KEY=VALUE" or "default".
  std::string where() const;
};

class Config {
 public:
  // Every key at its table default; throws std::logic_error if the table's own default is invalid.
  Config();

  // Typed getters; asking for a key that is not in the table, or with the wrong type, is a
  // programming error (std::logic_error). get_string serves string and choice keys.
  bool get_bool(const std::string& key) const;
  std::int64_t get_int(const std::string& key) const;
  double get_real(const std::string& key) const;
  const std::string& get_string(const std::string& key) const;
  const std::vector<double>& get_real_list(const std::string& key) const;

  bool is_set_by_user(const std::string& key) const;
  const Origin& origin(const std::string& key) const;

  // Parse `value` as the key's type (a list as YAML flow, "[1, 2, 3]"), check it against the table
  // and store it; throws InputError "<origin>: key 'KEY': <problem>; allowed: <what>".
  void set(const std::string& key, const std::string& value, const Origin& origin);

  // Cross-key checks done by the caller: throws InputError pointing at where `key` was set.
  void require(bool ok, const std::string& key, const std::string& message) const;

 private:
  friend class detail::ConfigReader;
  struct Entry {
    const ParamSpec* spec;
    detail::ConfigValue value;
    bool user_set = false;
    Origin origin;
  };
  const Entry& entry(const std::string& key) const;
  void assign(const ParamSpec& spec, detail::ConfigValue value, const Origin& origin);
  std::vector<Entry> entries_;  // in table order
};

// A config file (YAML, nested sections or dotted keys, `base: other.yaml` relative to the file
// to inherit from), then the --set overrides ("KEY=VALUE"), on top of the defaults.
Config load_config(const std::string& path, const std::vector<std::string>& overrides);

// The defaults with the --set overrides applied.
Config default_config(const std::vector<std::string>& overrides);

// Apply one --set argument "KEY=VALUE"; errors name "--set KEY=VALUE".
void apply_override(Config& config, const std::string& assignment);

// The fully resolved configuration as nested YAML, each key preceded by its doc and unit as a
// comment; load_config of it gives back the same Config.
std::string to_yaml(const Config& config);

// FNV-1a (64 bit) of the canonical resolved YAML (to_yaml without comments): equal for equal
// resolved values, whatever file, base or --set produced them.
std::uint64_t config_hash(const Config& config);

}  // namespace demcp
