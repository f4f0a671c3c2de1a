// SPDX-License-Identifier: MIT
// Bond events after the force evaluation: failure, reformation or permanent failure, and hardening
// (docs/model.md §5). Applied serially in bond-id order, so results do not depend on the thread count.
#pragma once
#include "demcp/model/system.hpp"

namespace demcp {

// Processes the bonds listed in s.bond_events.flagged (their failing flag says the mode).
void apply_bond_events(System& s);

// What the exponential scheme needs of the packing: the mean element diameter d̄ (its length scale)
// and the largest radius (how far from a bond centre an element can carry a bond within reach).
struct PackingScale {
  double mean_diameter, max_radius;
};
PackingScale packing_scale(const Elements& e);

// Raises the shear strength of bond b and of the bonds around it by the configured scheme.
void harden_around(System& s, std::uint32_t b, const PackingScale& scale);

}  // namespace demcp
