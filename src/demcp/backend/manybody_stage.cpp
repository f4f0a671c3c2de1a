// SPDX-License-Identifier: MIT
// The many-body stage (docs/derivations.md §2.3, docs/model.md §4): element terms in parallel over elements
// into entry-indexed outputs, then a pass over bonds that turns them into pair forces, so each output is
// written by one loop index only (deterministic on any thread count).
#include <cmath>
#include <stdexcept>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/gather.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/crystal/orientation.hpp"

namespace demcp::backend {

namespace {

bool manybody_on(const System& s) { return s.model.manybody.type != ManyBodyType::none; }

bool reference_current(const System& s) {
  const ManyBodyData& M = s.manybody;
  return M.X_active.size() == s.adjacency.entries.size() && M.pre.size() == s.elements.size() &&
         M.slot.size() == 2 * s.bonds.size();
}

bool needs_refresh(const System& s) { return s.manybody.stale || !s.manybody.changed.empty() || !reference_current(s); }

// Current vectors to element el's bonded neighbours, in its adjacency order (x_j - x_i, flipped at j ends).
void current_vectors(const System& s, std::size_t el, Vec3* out) {
  const BondAdjacency& adj = s.adjacency;
  for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
    const std::uint32_t entry = adj.entries[k];
    const Vec3 l = bond_branch(s, entry >> 1);
    out[k - adj.offset[el]] = (entry & 1u) ? Vec3(-l) : l;
  }
}

// ΔC in the crystal frame: the volumetric part, plus the cubic part for local_strain.
Mat6 crystal_dC(const ManyBodyModel& m) {
  Mat6 dC = volumetric_dC(m.K_v);
  if (m.type == ManyBodyType::local_strain) dC += cubic_voigt(m.dC11, m.dC12, m.dC44);
  return dC;
}

// Bond slots, element volumes and per-grain ΔC for the current adjacency.
void capture_reference(System& s) {
  ManyBodyData& M = s.manybody;
  const Elements& e = s.elements;
  const BondAdjacency& adj = s.adjacency;
  const Bonds& B = s.bonds;
  const std::size_t n = e.size(), entries = adj.entries.size();
  M.X_active.resize(entries);
  M.x.assign(entries, Vec3::Zero());
  M.f.assign(entries, Vec3::Zero());
  M.slot.assign(2 * B.size(), 0);
  for (std::size_t k = 0; k < entries; ++k) M.slot[adj.entries[k]] = static_cast<std::uint32_t>(k);
  // Ω_i: sphere volume over the solid fraction; a periodic cell knows its own, V_cell / Σ V_sphere
  // (a³/4 per element for FCC).
  M.omega.resize(n);
  double solid = 0;
  for (std::size_t el = 0; el < n; ++el) {
    M.omega[el] = 4.0 / 3.0 * M_PI * std::pow(e.radius[el], 3);
    solid += M.omega[el];
  }
  const double scale = s.cell.periodic ? s.cell.volume() / solid : 1.0 / s.model.manybody.solid_fraction;
  for (double& w : M.omega) w *= scale;
  // ΔC of each grain in the sample frame, R = gᵀ (crystal/orientation.hpp).
  const Mat6 dC = crystal_dC(s.model.manybody);
  M.dC.clear();
  if (s.model.grain_g.empty()) M.dC.push_back(dC);
  for (const Mat3& g : s.model.grain_g) M.dC.push_back(rotate_voigt_stiffness(dC, g.transpose()));
  M.pre.resize(n);
}

// Entry k's reference vector: the bond's branch at its last (re)formation, seen from the entry's
// element; zero once the bond has failed.
void set_reference(ManyBodyData& M, const Bonds& B, std::uint32_t entry, std::uint32_t k) {
  const std::uint32_t b = entry >> 1;
  if (B.state[b] != BondState::intact) M.X_active[k].setZero();
  else M.X_active[k] = (entry & 1u) ? Vec3(-B.ref_branch[b]) : B.ref_branch[b];
}

void precompute(System& s, std::size_t el) {
  const std::uint32_t begin = s.adjacency.offset[el];
  s.manybody.pre[el] =
      manybody_precompute(s.manybody.X_active.data() + begin, static_cast<int>(s.adjacency.offset[el + 1] - begin));
}

// After re-formations and failures alone only the two entries of each such bond and the V_i of its
// two ends change: the same values a full refresh computes, at a cost per event instead of per element.
void refresh_changed(System& s) {
  ManyBodyData& M = s.manybody;
  for (const std::uint32_t b : M.changed) {
    set_reference(M, s.bonds, 2 * b, M.slot[2 * b]);
    set_reference(M, s.bonds, 2 * b + 1, M.slot[2 * b + 1]);
  }
  for (const std::uint32_t b : M.changed) {
    precompute(s, s.bonds.i[b]);
    precompute(s, s.bonds.j[b]);
  }
  M.changed.clear();
}

}  // namespace

void refresh_manybody(System& s) {
  if (!manybody_on(s)) {
    s.manybody = ManyBodyData{};
    return;
  }
  if (!reference_current(s)) capture_reference(s);
  ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  for (std::uint32_t k = 0; k < adj.entries.size(); ++k) set_reference(M, s.bonds, adj.entries[k], k);
  // V_i over the intact bonds; < 3 non-coplanar ones switch the element's term
  // off (docs/derivations.md §2.3).
  for (std::size_t el = 0; el < s.elements.size(); ++el) precompute(s, el);
  M.changed.clear();
  M.stale = false;
}

void evaluate_manybody(System& s) {
  if (!manybody_on(s)) return;
  if (s.manybody.stale || !reference_current(s)) refresh_manybody(s);
  else if (!s.manybody.changed.empty()) refresh_changed(s);
  ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  const Elements& e = s.elements;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    const std::uint32_t begin = adj.offset[el], end = adj.offset[el + 1];
    current_vectors(s, el, M.x.data() + begin);
    const std::size_t grain = M.dC.size() == 1 ? 0 : static_cast<std::size_t>(e.grain[el]);
    manybody_energy_forces(M.X_active.data() + begin, M.x.data() + begin, static_cast<int>(end - begin),
                           M.pre[el], M.omega[el], M.dC[grain], M.f.data() + begin);
  }
}

Vec3 manybody_pair_force(const System& s, std::uint32_t b) {
  if (!manybody_on(s)) return Vec3::Zero();
  const ManyBodyData& M = s.manybody;
  // On j: i's term's force on j, and j's own term's reaction to its force on i.
  return M.f[M.slot[2 * b]] - M.f[M.slot[2 * b + 1]];
}

void cpu::gather_manybody_forces(System& s) {
  if (!manybody_on(s)) return;
  const ManyBodyData& M = s.manybody;
  // Entry k of an element's list, code c: the other end's term acts on the element through entry
  // slot[c ^ 1], and the element's own term's force on the other end comes back as a reaction.
  // A failed bond adds zero (its X_active is zero).
  add_gathered_forces(s.elements, s.adjacency,
                      [&](std::uint32_t k, std::uint32_t entry) { return Vec3(M.f[M.slot[entry ^ 1u]] - M.f[k]); });
}

void add_manybody_stiffness(const System& s, std::vector<double>& k_tr) {
  if (!manybody_on(s)) return;
  if (needs_refresh(s))
    throw std::logic_error("add_manybody_stiffness: call refresh_manybody after the bonds changed");
  const ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  const Bonds& B = s.bonds;
  std::vector<double> lambda(M.dC.size());
  for (std::size_t g = 0; g < M.dC.size(); ++g) lambda[g] = strain_eigenvalue_bound(M.dC[g]);
  std::vector<double> k_nb;
  for (std::size_t el = 0; el < s.elements.size(); ++el) {
    const std::uint32_t begin = adj.offset[el], end = adj.offset[el + 1];
    k_nb.resize(end - begin);
    const std::size_t grain = M.dC.size() == 1 ? 0 : static_cast<std::size_t>(s.elements.grain[el]);
    k_tr[el] += manybody_stiffness_bound(M.X_active.data() + begin, static_cast<int>(end - begin), M.pre[el],
                                         M.omega[el], lambda[grain], k_nb.data());
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t entry = adj.entries[k];
      const std::uint32_t b = entry >> 1;
      k_tr[(entry & 1u) ? B.i[b] : B.j[b]] += k_nb[k - begin];
    }
  }
}

double manybody_energy(const System& s) {
  if (!manybody_on(s)) return 0.0;
  if (needs_refresh(s))
    throw std::logic_error("manybody_energy: call refresh_manybody after the bonds changed");
  const ManyBodyData& M = s.manybody;
  const BondAdjacency& adj = s.adjacency;
  std::vector<Vec3> x, f;
  double energy = 0;
  for (std::size_t el = 0; el < s.elements.size(); ++el) {
    const std::uint32_t begin = adj.offset[el], end = adj.offset[el + 1];
    x.resize(end - begin);
    f.resize(end - begin);
    current_vectors(s, el, x.data());
    const std::size_t grain = M.dC.size() == 1 ? 0 : static_cast<std::size_t>(s.elements.grain[el]);
    energy += manybody_energy_forces(M.X_active.data() + begin, x.data(), static_cast<int>(end - begin), M.pre[el],
                                     M.omega[el], M.dC[grain], f.data());
  }
  return energy;
}

}  // namespace demcp::backend
