// SPDX-License-Identifier: MIT
#include "demcp/bonds/manybody_reference.hpp"

#include "demcp/bonds/network.hpp"
#include "demcp/manybody/local_strain_energy.hpp"

namespace demcp {

namespace {

// Whether the term's data describes the current bond lists (a refresh since the last rebuild).
bool data_current(const System& s) {
  const ManyBodyData& M = s.manybody;
  return !M.stale && M.X_active.size() == s.adjacency.entries.size() && M.x.size() == M.X_active.size() &&
         M.pre.size() == s.elements.size();
}

// Element el's best-fit F over its reference vectors of the last refresh and its current bond vectors
// (into the term's scratch, which the next evaluation overwrites); valid: whether its term is on.
Mat3 element_gradient(System& s, std::uint32_t el, bool& valid) {
  ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  const std::uint32_t begin = adj.offset[el], end = adj.offset[el + 1];
  for (std::uint32_t k = begin; k < end; ++k) {
    const std::uint32_t entry = adj.entries[k];
    const Vec3 l = bond_branch(s, entry >> 1);
    M.x[k] = (entry & 1u) ? Vec3(-l) : l;
  }
  valid = M.pre[el].valid;
  return manybody_deformation_gradient(M.X_active.data() + begin, M.x.data() + begin, static_cast<int>(end - begin),
                                       M.pre[el]);
}

}  // namespace

void set_manybody_reference(System& s, std::uint32_t b) {
  Bonds& B = s.bonds;
  B.ref_branch[b] = bond_branch(s, b);
  if (s.model.manybody.type == ManyBodyType::none || !data_current(s)) return;
  bool valid_i = false, valid_j = false;
  const Mat3 F_i = element_gradient(s, B.i[b], valid_i), F_j = element_gradient(s, B.j[b], valid_j);
  if (!valid_i && !valid_j) return;
  const Mat3 F = valid_i && valid_j ? Mat3(0.5 * (F_i + F_j)) : valid_i ? F_i : F_j;
  B.ref_branch[b] = polar_rotation(F).transpose() * B.ref_branch[b];
}

}  // namespace demcp
