// SPDX-License-Identifier: MIT
// docs/config.md rendered from the parameter table; demcp_config_docs writes it.
#pragma once
#include <string>

namespace demcp {

// The configuration reference: one Markdown table per section (key, type, unit, default,
// allowed values, description), in the order of the parameter table.
std::string config_reference_markdown();

}  // namespace demcp
