// SPDX-License-Identifier: MIT
// The state a run evolves and a checkpoint saves: everything else (the model, the caches of the
// terms, the stages' scratch) is rebuilt from the configuration and this state.
#pragma once
#include <cstdint>

#include "demcp/core/bonds.hpp"
#include "demcp/core/cell.hpp"
#include "demcp/core/elements.hpp"

namespace demcp {

struct State {
  Elements elements;
  Bonds bonds;
  Cell cell;
  double dt = 0;
  double time = 0;
  std::uint64_t step = 0;
  BondCounters counters;
};

}  // namespace demcp
