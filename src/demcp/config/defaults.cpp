// SPDX-License-Identifier: MIT
#include "demcp/config/defaults.hpp"

namespace demcp {

const Config& table_defaults() {
  static const Config defaults;
  return defaults;
}

}  // namespace demcp
