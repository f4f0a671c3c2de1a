// SPDX-License-Identifier: MIT
// The many-body term's reference vector of a bond (re)formed or created during a run (docs/model.md §4).
#pragma once
#include "demcp/model/system.hpp"

namespace demcp {

// Sets bond b's ref_branch, after a re-formation or its creation, to its current branch with the rotation
// of its neighbourhood taken out, R̄ᵀ branch: R̄ is the polar rotation of the mean of the best-fit F of its
// two ends' terms (of the one end whose term is on; the identity where neither is, or the term is off).
// The bond then adds no stretch of its own to either end's fit, and a rigidly rotated neighbourhood
// stays strain-free. Where an end's reference fabric is ill-conditioned (condition number above 100), the
// bond keeps the reference it has. Reads the term's data of its last refresh, so every event of one step
// sees the same neighbourhoods; without current data R̄ is the identity. Call after reset_bond or add_bond
// and before the per-element bond lists are rebuilt.
void set_manybody_reference(System& s, std::uint32_t b);

}  // namespace demcp
