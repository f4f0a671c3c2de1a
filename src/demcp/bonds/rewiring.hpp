// SPDX-License-Identifier: MIT
// Rewiring (docs/model.md §5, beyond the paper): elements that come within the bonding gap during
// deformation form new bonds, as assembly would have bonded them. A pair that has a bond in any state
// gets none: an intact or re-formable bond already joins it, and a permanently failed one stays broken
// for good (docs/model.md §5), so cracks do not heal.
#pragma once
#include "demcp/model/system.hpp"

namespace demcp {

// Appends a bond for each pair of s.rewiring.new_pairs (backend::collect_rewiring_pairs), in that sorted order:
// stress-free at the current geometry, stiffness from its direction in the grains' crystal frame,
// the configured strengths; counts them in s.counters.created. Rebuilds the per-element bond lists and
// marks the contact list and the many-body data stale when it created any. Returns how many.
std::size_t create_rewired_bonds(System& s);

}  // namespace demcp
