// SPDX-License-Identifier: MIT
#include "demcp/bonds/rewiring.hpp"

#include "demcp/bonds/manybody_reference.hpp"
#include "demcp/bonds/network.hpp"

namespace demcp {

std::size_t create_rewired_bonds(System& s) {
  const std::size_t added = s.rewiring.new_pairs.size();
  if (added == 0) return 0;
  Bonds& B = s.bonds;
  // Grow by a quarter rather than let each array double on its own.
  if (B.size() + added > B.i.capacity()) reserve_bonds(B, B.size() + added + B.size() / 4);
  for (const PairCandidate& p : s.rewiring.new_pairs) set_manybody_reference(s, add_bond(s, p.i, p.j, p.image));
  s.counters.created += added;
  s.rewiring.new_pairs.clear();
  build_adjacency(s);
  s.contacts.x_at_build.clear();  // the list holds each pair's bond id: rebuild it
  s.manybody.stale = true;        // V_i over the new bonds too
  return added;
}

}  // namespace demcp
