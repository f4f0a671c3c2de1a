// SPDX-License-Identifier: MIT
// One VTU frame of a System: elements as points with their fields, bonds as lines with their state.
#pragma once
#include <filesystem>

#include "demcp/model/system.hpp"
#include "demcp/simulation/fields.hpp"

namespace demcp {

void write_frame(const std::filesystem::path& path, const System& s, const ElementFields& fields);

}  // namespace demcp
