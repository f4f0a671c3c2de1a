// SPDX-License-Identifier: MIT
// Contact stage of the CPU back-end: a Verlet list of near, unbonded pairs, rebuilt when any element
// has moved half the skin; forces evaluated per contact, then gathered per element in contact order.
#include <algorithm>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/gather.hpp"
#include "demcp/bonds/contact.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/neighbor/pair_search.hpp"

namespace demcp::backend {

namespace {

void rebuild_contact_list(System& s) {
  ContactList& c = s.contacts;
  const Elements& e = s.elements;
  double r_max = 0, r_min = 1e300;
  for (double r : e.radius) {
    r_max = std::max(r_max, r);
    r_min = std::min(r_min, r);
  }
  c.skin = 0.2 * r_min;
  c.pairs = find_pairs(e.x, 2 * r_max + c.skin, s.cell);
  c.bond.resize(c.pairs.size());
  c.force_j.assign(c.pairs.size(), Vec3::Zero());
  for (std::size_t k = 0; k < c.pairs.size(); ++k) c.bond[k] = find_bond(s, c.pairs[k].i, c.pairs[k].j);
  c.x_at_build = e.x;
  // Per-element contact lists in contact order (2*contact + 1 when the element is the j end).
  c.adjacency.offset.assign(e.size() + 1, 0);
  for (const PairCandidate& p : c.pairs) {
    ++c.adjacency.offset[p.i + 1];
    ++c.adjacency.offset[p.j + 1];
  }
  for (std::size_t k = 0; k < e.size(); ++k) c.adjacency.offset[k + 1] += c.adjacency.offset[k];
  c.adjacency.entries.resize(c.adjacency.offset[e.size()]);
  std::vector<std::uint32_t> fill(c.adjacency.offset.begin(), c.adjacency.offset.end() - 1);
  for (std::uint32_t k = 0; k < c.pairs.size(); ++k) {
    c.adjacency.entries[fill[c.pairs[k].i]++] = 2 * k;
    c.adjacency.entries[fill[c.pairs[k].j]++] = 2 * k + 1;
  }
}

bool list_is_stale(const System& s) {
  const ContactList& c = s.contacts;
  if (c.x_at_build.size() != s.elements.size()) return true;
  const double limit2 = 0.25 * c.skin * c.skin;
  for (std::size_t k = 0; k < s.elements.size(); ++k)
    if ((s.elements.x[k] - c.x_at_build[k]).squaredNorm() > limit2) return true;
  return false;
}

}  // namespace

void evaluate_contacts(System& s) {
  if (list_is_stale(s)) rebuild_contact_list(s);
  ContactList& c = s.contacts;
  const Elements& e = s.elements;
  const double modulus = s.model.contact.modulus;
  const auto n = static_cast<std::ptrdiff_t>(c.pairs.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ki = 0; ki < n; ++ki) {
    const auto k = static_cast<std::size_t>(ki);
    const PairCandidate& p = c.pairs[k];
    // An intact bond carries the pair; contact acts only once it is gone.
    if (c.bond[k] != no_bond && s.bonds.state[c.bond[k]] == BondState::intact) {
      c.force_j[k] = Vec3::Zero();
      continue;
    }
    Vec3 branch = e.x[p.j] - e.x[p.i];
    if (s.cell.periodic) branch += s.cell.shift(p.image);
    const double ri = e.radius[p.i], rj = e.radius[p.j];
    c.force_j[k] = contact_force(contact_stiffness(modulus, ri, rj), branch, ri, rj);
  }
}

void cpu::gather_contact_forces(System& s) {
  const ContactList& c = s.contacts;
  add_gathered_forces(s.elements, c.adjacency, [&](std::uint32_t, std::uint32_t entry) {
    return (entry & 1u) ? c.force_j[entry >> 1] : Vec3(-c.force_j[entry >> 1]);
  });
}

}  // namespace demcp::backend
