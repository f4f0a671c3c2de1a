// SPDX-License-Identifier: MIT
#include "demcp/bonds/manybody_reference.hpp"

#include <Eigen/Eigenvalues>

#include "demcp/bonds/network.hpp"
#include "demcp/manybody/local_strain_energy.hpp"

namespace demcp {

namespace {

// Above this condition number of an element's reference fabric a re-formed bond keeps its reference.
constexpr double kMaxCondition = 100.0;

// Whether the term's data describes the current bond lists (a refresh since the last rebuild).
bool data_current(const System& s) {
  const ManyBodyData& M = s.manybody;
  return !M.stale && M.X_active.size() == s.adjacency.entries.size() && M.x.size() == M.X_active.size() &&
         M.pre.size() == s.elements.size();
}

// Element el's best-fit F over its reference vectors of the last refresh and its current bond vectors
// (into the term's scratch, which the next evaluation overwrites); its term is on (pre valid).
Mat3 element_gradient(System& s, std::uint32_t el) {
  ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  const std::uint32_t begin = adj.offset[el], end = adj.offset[el + 1];
  for (std::uint32_t k = begin; k < end; ++k) {
    const std::uint32_t entry = adj.entries[k];
    const Vec3 l = bond_branch(s, entry >> 1);
    M.x[k] = (entry & 1u) ? Vec3(-l) : l;
  }
  return manybody_deformation_gradient(M.X_active.data() + begin, M.x.data() + begin, static_cast<int>(end - begin),
                                       M.pre[el]);
}

// Whether el's reference fabric V = Σ X Xᵀ has a condition number of at most kMaxCondition.
bool well_conditioned(const System& s, std::uint32_t el) {
  const ManyBodyData& M = s.manybody;
  Mat3 V = Mat3::Zero();
  for (std::uint32_t k = s.adjacency.offset[el]; k < s.adjacency.offset[el + 1]; ++k)
    V.noalias() += M.X_active[k] * M.X_active[k].transpose();
  const Vec3 lambda = Eigen::SelfAdjointEigenSolver<Mat3>(V, Eigen::EigenvaluesOnly).eigenvalues();
  return lambda[2] <= kMaxCondition * lambda[0];
}

}  // namespace

void set_manybody_reference(System& s, std::uint32_t b) {
  Bonds& B = s.bonds;
  const Vec3 branch = bond_branch(s, b);
  if (s.model.manybody.type == ManyBodyType::none || !data_current(s)) {
    B.ref_branch[b] = branch;
    return;
  }
  const std::uint32_t ends[2] = {B.i[b], B.j[b]};
  Mat3 sum = Mat3::Zero();
  int fits = 0;
  for (const std::uint32_t el : ends) {
    if (!s.manybody.pre[el].valid) continue;
    // A fit that is nearly exact along some direction amplifies any mismatch between its reference
    // vectors by its condition number: there a new reference in today's geometry beside older ones
    // would strain the element arbitrarily. Such a bond keeps its reference (a created one, add_bond's:
    // its branch now).
    if (!well_conditioned(s, el)) return;
    sum += element_gradient(s, el);
    ++fits;
  }
  B.ref_branch[b] = fits == 0 ? branch : Vec3(polar_rotation(sum / fits).transpose() * branch);
}

}  // namespace demcp
