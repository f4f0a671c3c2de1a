// SPDX-License-Identifier: MIT
#include "demcp/bonds/network.hpp"

#include <algorithm>

namespace demcp {

void reserve_bonds(Bonds& B, std::size_t n) {
  B.i.reserve(n); B.j.reserve(n); B.image.reserve(n); B.gap0.reserve(n); B.kn.reserve(n); B.ks.reserve(n);
  B.tensile_strength.reserve(n); B.shear_strength.reserve(n); B.rest_length.reserve(n); B.ref_branch.reserve(n);
  B.branch_prev.reserve(n); B.fs.reserve(n); B.mt.reserve(n); B.mb.reserve(n);
  B.slip.reserve(n); B.times_reformed.reserve(n); B.state.reserve(n); B.force_j.reserve(n);
  B.torque_i.reserve(n); B.failing.reserve(n);
}

BondStiffness bond_stiffness(const System& s, std::uint32_t a, std::uint32_t b, const Vec3& n_lab) {
  const Model& m = s.model;
  const double kn0 = m.bond.modulus / (s.elements.radius[a] + s.elements.radius[b]);
  const double ks0 = kn0 / m.bond.stiffness_ratio;
  auto factors = [&](std::int32_t grain) {
    const Vec3 n_crystal = m.grain_g.empty() ? n_lab : Vec3(m.grain_g[static_cast<std::size_t>(grain)] * n_lab);
    return std::pair{direction_factor(m.normal_law, n_crystal), direction_factor(m.shear_law, n_crystal)};
  };
  const std::int32_t ga = s.elements.grain[a], gb = s.elements.grain[b];
  if (gb != ga && m.boundary_bonds == Model::BoundaryBonds::contact_grain) {
    // The contact point lies R + gap/2 from either centre: nearer the smaller element's (a on a tie).
    const auto [fn, fs] = factors(s.elements.radius[b] < s.elements.radius[a] ? gb : ga);
    return {kn0 * fn, ks0 * fs};
  }
  auto [fn, fs] = factors(ga);
  if (gb != ga) {
    const auto [fn_b, fs_b] = factors(gb);
    fn = 0.5 * (fn + fn_b);
    fs = 0.5 * (fs + fs_b);
  }
  return {kn0 * fn, ks0 * fs};
}

void reset_bond(System& s, std::uint32_t b) {
  Bonds& B = s.bonds;
  const Vec3 branch = bond_branch(s, b);
  const double length = branch.norm();
  const BondStiffness k = bond_stiffness(s, B.i[b], B.j[b], branch / length);
  B.kn[b] = k.kn;
  B.ks[b] = k.ks;
  B.rest_length[b] = length;
  B.branch_prev[b] = branch;
  B.fs[b] = Vec3::Zero();
  B.mt[b] = 0;
  B.mb[b] = Vec3::Zero();
  B.state[b] = BondState::intact;
}

std::uint32_t add_bond(System& s, std::uint32_t i, std::uint32_t j, const std::array<std::int8_t, 3>& image) {
  Bonds& B = s.bonds;
  const auto b = static_cast<std::uint32_t>(B.size());
  const double ri = s.elements.radius[i], rj = s.elements.radius[j];
  B.i.push_back(i);
  B.j.push_back(j);
  B.image.push_back(image);
  B.kn.push_back(0);
  B.ks.push_back(0);
  B.tensile_strength.push_back(s.model.bond.tensile_strength);
  B.shear_strength.push_back(s.model.bond.shear_strength);
  B.rest_length.push_back(0);
  B.ref_branch.push_back(bond_branch(s, b));
  B.branch_prev.push_back(Vec3::Zero());
  B.fs.push_back(Vec3::Zero());
  B.mt.push_back(0);
  B.mb.push_back(Vec3::Zero());
  B.slip.push_back(Vec3::Zero());
  B.times_reformed.push_back(0);
  B.state.push_back(BondState::intact);
  B.force_j.push_back(Vec3::Zero());
  B.torque_i.push_back(Vec3::Zero());
  B.failing.push_back(0);
  B.gap0.push_back(0);
  reset_bond(s, b);
  B.gap0[b] = B.rest_length[b] - ri - rj;
  return b;
}

double bonding_cutoff(const System& s) {
  const Elements& e = s.elements;
  const double r_max = e.size() ? *std::max_element(e.radius.begin(), e.radius.end()) : 0.0;
  return 2.0 * r_max * (1.0 + 0.5 * s.model.bond.gap_tolerance) * (1.0 + 1e-9);
}

bool within_bonding_gap(const System& s, std::uint32_t i, std::uint32_t j, const Vec3& branch) {
  const double ri = s.elements.radius[i], rj = s.elements.radius[j];
  const double gap = branch.norm() - ri - rj;
  return gap <= s.model.bond.gap_tolerance * 0.5 * (ri + rj) * (1.0 + 1e-9);
}

std::uint32_t find_bond(const System& s, std::uint32_t i, std::uint32_t j) {
  for (std::uint32_t k = s.adjacency.offset[i]; k < s.adjacency.offset[i + 1]; ++k) {
    const std::uint32_t b = s.adjacency.entries[k] >> 1;
    if (s.bonds.i[b] == i && s.bonds.j[b] == j) return b;
  }
  return no_bond;
}

void create_bond_network(System& s) {
  s.bonds = Bonds{};
  const Elements& e = s.elements;
  std::vector<PairCandidate> bonded;
  for (const PairCandidate& p : find_pairs(e.x, bonding_cutoff(s), s.cell)) {
    Vec3 branch = e.x[p.j] - e.x[p.i];
    if (s.cell.periodic) branch += s.cell.shift(p.image);
    if (within_bonding_gap(s, p.i, p.j, branch)) bonded.push_back(p);
  }
  // Room for the bonds rewiring will add, so the run does not reallocate every array at its first ones.
  reserve_bonds(s.bonds, bonded.size() + (s.model.bond.rewiring ? bonded.size() / 4 : 0));
  for (const PairCandidate& p : bonded) add_bond(s, p.i, p.j, p.image);
  build_adjacency(s);
}

void build_adjacency(System& s) { s.adjacency = bond_adjacency(s.elements.size(), s.bonds.i, s.bonds.j); }

BondAdjacency bond_adjacency(std::size_t n, const std::vector<std::uint32_t>& i, const std::vector<std::uint32_t>& j) {
  BondAdjacency adj;
  adj.offset.assign(n + 1, 0);
  for (std::size_t b = 0; b < i.size(); ++b) {
    ++adj.offset[i[b] + 1];
    ++adj.offset[j[b] + 1];
  }
  for (std::size_t e = 0; e < n; ++e) adj.offset[e + 1] += adj.offset[e];
  adj.entries.resize(adj.offset[n]);
  std::vector<std::uint32_t> fill(adj.offset.begin(), adj.offset.end() - 1);
  // Bonds in id order, so each element's list is sorted by bond id: the gather adds in a fixed order.
  for (std::uint32_t b = 0; b < i.size(); ++b) {
    adj.entries[fill[i[b]]++] = 2 * b;
    adj.entries[fill[j[b]]++] = 2 * b + 1;
  }
  return adj;
}

std::vector<int> coordination(const System& s) {
  std::vector<int> z(s.elements.size(), 0);
  for (std::size_t b = 0; b < s.bonds.size(); ++b)
    if (s.bonds.state[b] == BondState::intact) {
      ++z[s.bonds.i[b]];
      ++z[s.bonds.j[b]];
    }
  return z;
}

}  // namespace demcp
