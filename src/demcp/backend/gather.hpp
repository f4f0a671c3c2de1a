// SPDX-License-Identifier: MIT
// The fixed-order per-element sums of the CPU back-end's force stages (bond-indexed outputs, no
// scatter); backend.hpp lists what the rest of the code calls.
#pragma once
#include <cstddef>
#include <cstdint>

#include "demcp/core/bonds.hpp"
#include "demcp/core/elements.hpp"
#include "demcp/model/system.hpp"

namespace demcp::backend::cpu {

// Adds to each element's resultant force the sum of force_of(k, entry) over the entries k of its list
// in adj, in list order: the same bits for any thread count.
template <class ForceOf>
void add_gathered_forces(Elements& e, const BondAdjacency& adj, ForceOf&& force_of) {
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    Vec3 f = Vec3::Zero();
    for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) f += force_of(k, adj.entries[k]);
    e.force[el] += f;
  }
}

// Adds the many-body term's forces to each element's resultant (called by gather_forces).
void gather_manybody_forces(System& s);
// Adds the contact forces to each element's resultant (called by gather_forces).
void gather_contact_forces(System& s);

}  // namespace demcp::backend::cpu
