// SPDX-License-Identifier: MIT
// A bond seen from one of its ends: the geometry that the per-element stiffness sums read, one loop
// for both of them (the critical time step, dynamics/step.cpp; the static solver's scaling,
// loading/linear_response.cpp), each with its own springs.
#pragma once
#include <cstdint>

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"

namespace demcp {

struct BondEnd {
  std::uint32_t bond = 0, element = 0;
  Vec3 n = Vec3::Zero();  // unit branch, i to j
  double arm = 0;         // from the element's centre to the middle of the gap (m)
  BondSection section{};  // of the bond's radius
};

namespace detail {
inline BondEnd bond_end(const System& s, std::uint32_t b, std::uint32_t el, const Vec3& branch, double l) {
  const double gap = l - s.elements.radius[s.bonds.i[b]] - s.elements.radius[s.bonds.j[b]];
  return {b, el, branch / l, s.elements.radius[el] + 0.5 * gap, bond_section(bond_radius(s, b))};
}
}  // namespace detail

// Bond b at its end el.
inline BondEnd bond_end(const System& s, std::uint32_t b, std::uint32_t el) {
  const Vec3 branch = bond_branch(s, b);
  return detail::bond_end(s, b, el, branch, branch.norm());
}

// add(end) at both ends (i, then j) of every intact bond, and of the failed ones too when failed_too,
// in bond order.
template <class Add>
void for_each_bond_end(const System& s, bool failed_too, Add&& add) {
  const Bonds& B = s.bonds;
  for (std::uint32_t b = 0; b < B.size(); ++b) {
    if (!failed_too && B.state[b] != BondState::intact) continue;
    const Vec3 branch = bond_branch(s, b);
    const double l = branch.norm();
    for (std::uint32_t el : {B.i[b], B.j[b]}) add(detail::bond_end(s, b, el, branch, l));
  }
}

}  // namespace demcp
