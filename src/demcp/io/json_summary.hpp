// SPDX-License-Identifier: MIT
// Machine-written run metadata (summary.json, stiffness.json, fit.json; docs/outputs.md): pretty-printed
// JSON written atomically. Quantities that do not exist (strain_at_fracture without a fracture) are
// NaN in the engine and null in the file.
#pragma once
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "demcp/io/atomic_file.hpp"

namespace demcp {

// null for NaN or infinity, else the number. nlohmann::json would also dump a stored NaN as null,
// but converting here makes the in-memory value (and so is_null()) agree with the file.
inline nlohmann::json json_number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// The JSON text as written: 2-space indent, one trailing newline, non-finite numbers as null.
// Doubles are printed shortest-round-trip, so they read back to the same bits.
inline std::string json_text(const nlohmann::json& value) { return value.dump(2) + '\n'; }

// Writes `value` to `path` atomically (write_file_atomically).
inline void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value) {
  write_file_atomically(path, json_text(value));
}

}  // namespace demcp
