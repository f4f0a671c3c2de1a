// SPDX-License-Identifier: MIT
// The parameter table's defaults, typed: what the Model's default values are read from
// (model/model.hpp), so that the table stays their only source.
#pragma once
#include <cstdint>
#include <string>

#include "demcp/config/config.hpp"

namespace demcp {

// Every key at its table default (built once, on first use).
const Config& table_defaults();

inline double default_real(const std::string& key) { return table_defaults().get_real(key); }
inline std::int64_t default_int(const std::string& key) { return table_defaults().get_int(key); }
inline bool default_bool(const std::string& key) { return table_defaults().get_bool(key); }
inline const std::string& default_string(const std::string& key) { return table_defaults().get_string(key); }

}  // namespace demcp
