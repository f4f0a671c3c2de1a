// SPDX-License-Identifier: MIT
#include "demcp/backend/backend.hpp"
#include "demcp/backend/gather.hpp"

#include <algorithm>

#include "demcp/bonds/failure.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/model/damping.hpp"

namespace demcp::backend {

namespace {
// How far ahead the loops that gather scattered data prefetch it: in blocks of bonds or in elements
// (8: about the memory latency over the time one costs; 4 measured slower, 16 no faster).
constexpr std::ptrdiff_t prefetch_distance = 8;
ParallelBondParams bond_params(const System& s, std::uint32_t b) {
  return {s.bonds.kn[b], s.bonds.ks[b], bond_radius(s, b), s.model.bond.moment_factor,
          s.model.bond.moment_contribution};
}
ParallelBondState bond_state(const System& s, std::uint32_t b) {
  const Bonds& B = s.bonds;
  return {B.rest_length[b], bond_normal_force(s, b), B.fs[b], B.mt[b], B.mb[b], B.slip[b]};
}
}  // namespace

void evaluate_bonds(System& s) {
  Bonds& B = s.bonds;
  const Elements& e = s.elements;
  const double dt = s.dt;
  const StrengthRules rules = s.model.bond.rules;
  const double moment_factor = s.model.bond.moment_factor, beta = s.model.bond.moment_contribution;
  const double radius_multiplier = s.model.bond.radius_multiplier;
  const Mat3 H = s.cell.periodic ? s.cell.H : Mat3::Zero();
  // Raw pointers, so the compiler sees that the stores below cannot move the arrays themselves.
  const Vec3 *const x = e.x.data(), *const omega = e.omega.data();
  const double* const radius = e.radius.data();
  const std::uint32_t *const bi_ = B.i.data(), *const bj_ = B.j.data();
  const std::array<std::int8_t, 3>* const image = B.image.data();
  const BondState* const state = B.state.data();
  const double *const kn = B.kn.data(), *const ks = B.ks.data();
  const double *const rest_length = B.rest_length.data(), *const tensile = B.tensile_strength.data(),
               *const cohesion = B.shear_strength.data();
  double* const mt = B.mt.data();
  Vec3 *const fs = B.fs.data(), *const mb = B.mb.data(), *const slip = B.slip.data(),
       *const branch_prev = B.branch_prev.data();
  Vec3 *const force_j = B.force_j.data(), *const torque_i = B.torque_i.data();
  std::uint8_t* const failing = B.failing.data();
  const auto n = static_cast<std::ptrdiff_t>(B.size());
  constexpr std::ptrdiff_t width = Lanes::size();

  // One bond per SIMD lane: the lanes of a block evaluate bond_of(0 .. width-1) and store bonds
  // [store_from, store_to). One body for all bonds, intact or not: a failed bond keeps its history and
  // its outputs are zero.
  const auto evaluate_block = [&](auto bond_of, std::ptrdiff_t store_from, std::ptrdiff_t store_to) {
    // A field of the lanes' bonds or elements as one Lanes (the compiler builds it with inserts; with
    // consecutive bonds, from constant offsets).
    const auto lanes = [&](auto&& value) { return Lanes([&](auto k) { return value(k()); }); };
    const auto vec_lanes = [&](auto&& vec) {
      return Vec3Lanes{lanes([&](std::size_t k) { return vec(k).x(); }), lanes([&](std::size_t k) { return vec(k).y(); }),
                       lanes([&](std::size_t k) { return vec(k).z(); })};
    };
    std::uint32_t i[width], j[width];
    for (std::ptrdiff_t k = 0; k < width; ++k) {
      i[k] = bi_[bond_of(k)];
      j[k] = bj_[bond_of(k)];
    }
    ParallelBondInputT<Lanes> in;
    // x_j - x_i plus the periodic image shift (zero in an open cell: no branch in the loop).
    Lanes cells[3];
    for (int c = 0; c < 3; ++c) cells[c] = lanes([&](std::size_t k) { return static_cast<double>(image[bond_of(k)][c]); });
    const auto shift = [&](int row) { return H(row, 0) * cells[0] + H(row, 1) * cells[1] + H(row, 2) * cells[2]; };
    in.branch = vec_lanes([&](std::size_t k) { return x[j[k]]; }) - vec_lanes([&](std::size_t k) { return x[i[k]]; }) +
                Vec3Lanes{shift(0), shift(1), shift(2)};
    in.branch_prev = vec_lanes([&](std::size_t k) { return branch_prev[bond_of(k)]; });
    in.dtheta_i = dt * vec_lanes([&](std::size_t k) { return omega[i[k]]; });
    in.dtheta_j = dt * vec_lanes([&](std::size_t k) { return omega[j[k]]; });
    in.radius_i = lanes([&](std::size_t k) { return radius[i[k]]; });
    in.radius_j = lanes([&](std::size_t k) { return radius[j[k]]; });
    const ParallelBondParamsT<Lanes> p{lanes([&](std::size_t k) { return kn[bond_of(k)]; }),
                                       lanes([&](std::size_t k) { return ks[bond_of(k)]; }),
                                       bond_radius<Lanes>(radius_multiplier, in.radius_i, in.radius_j), moment_factor, beta};
    // The normal force is not history (total form): the kernel neither reads nor stores it.
    const ParallelBondStateT<Lanes> st{lanes([&](std::size_t k) { return rest_length[bond_of(k)]; }), Lanes(0.0),
                                       vec_lanes([&](std::size_t k) { return fs[bond_of(k)]; }),
                                       lanes([&](std::size_t k) { return mt[bond_of(k)]; }),
                                       vec_lanes([&](std::size_t k) { return mb[bond_of(k)]; }),
                                       vec_lanes([&](std::size_t k) { return slip[bond_of(k)]; })};
    const ParallelBondOutputT<Lanes> out = evaluate_parallel_bond(p, st, in);
    const auto at = [](const Vec3Lanes& v, std::ptrdiff_t k) { return Vec3(v.x[k], v.y[k], v.z[k]); };
    for (std::ptrdiff_t b = store_from; b < store_to; ++b) {
      const std::ptrdiff_t k = b - bond_of(0);
      if (state[b] == BondState::intact) {
        fs[b] = at(out.next.fs, k);
        mt[b] = out.next.mt[k];
        mb[b] = at(out.next.mb, k);
        slip[b] = at(out.next.slip, k);
        branch_prev[b] = at(in.branch, k);
        force_j[b] = at(out.force_j, k);
        torque_i[b] = at(out.torque_i, k);
        failing[b] = static_cast<std::uint8_t>(
            failure_mode(rules, out.sigma[k], out.tau[k], out.normal_stress[k], tensile[b], cohesion[b]));
      } else {
        force_j[b] = Vec3::Zero();
        torque_i[b] = Vec3::Zero();
        failing[b] = 0;
      }
    }
  };

  // Full blocks of consecutive bonds, in parallel; a bond's block, and so its arithmetic, does not
  // depend on the thread count. The i ends run in element order, which the hardware prefetcher
  // follows; the j ends jump along the Morton curve, so their positions and spins are prefetched a
  // few blocks ahead (measured: the bond stage 25 % faster at 1e5 elements, docs/performance.md).
  const std::ptrdiff_t full_blocks = n / width;
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t block = 0; block < full_blocks; ++block) {
    const std::ptrdiff_t first = block * width;
    if (block + prefetch_distance < full_blocks)
      for (std::ptrdiff_t k = 0; k < width; ++k) {
        const std::uint32_t ahead = bj_[first + prefetch_distance * width + k];
        __builtin_prefetch(x + ahead);
        __builtin_prefetch(omega + ahead);
      }
    evaluate_block([first](std::ptrdiff_t k) { return first + k; }, first, first + width);
  }
  // The rest, after the parallel loop: lanes past the last bond repeat it, so that their loads stay in
  // bounds; only the rest is stored.
  const std::ptrdiff_t rest = full_blocks * width;
  if (rest < n) evaluate_block([rest, n](std::ptrdiff_t k) { return std::min(rest + k, n - 1); }, rest, n);
}

void gather_forces(System& s) {
  Elements& e = s.elements;
  const Bonds& B = s.bonds;
  const BondAdjacency& adj = s.adjacency;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    // An element's j-end bonds lie scattered among the bonds of lower elements: fetch those of an
    // element a few ahead.
    if (ei + prefetch_distance < n)
      for (std::uint32_t k = adj.offset[el + prefetch_distance]; k < adj.offset[el + prefetch_distance + 1]; ++k) {
        const std::uint32_t b = adj.entries[k] >> 1;
        __builtin_prefetch(B.force_j.data() + b);
        __builtin_prefetch(B.torque_i.data() + b);
        __builtin_prefetch(B.branch_prev.data() + b);
      }
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
      const std::uint32_t entry = adj.entries[k];
      const std::uint32_t b = entry >> 1;
      // At the j end +force_j and torque_on_j (branch_prev is the branch of this evaluation; a failed
      // bond's force and torque are zero), at the i end -force_j and torque_i. Blended, not branched:
      // which end an entry is, is a coin toss for the branch predictor.
      const double j_end = static_cast<double>(entry & 1u);
      const Vec3 force = B.force_j[b], torque = B.torque_i[b];
      f += (2.0 * j_end - 1.0) * force;
      t += j_end * torque_on_j(torque, B.branch_prev[b], force) + (1.0 - j_end) * torque;
    }
    e.force[el] = f;
    e.torque[el] = t;
  }
  cpu::gather_manybody_forces(s);
  if (s.model.contact.enabled) cpu::gather_contact_forces(s);
}

void measure_balance(System& s) {
  const Elements& e = s.elements;
  // Serial sums in index order, so the reported figures are the same bits for any thread count.
  double unbalanced = 0, bond_force = 0;
  std::size_t free_count = 0, intact = 0;
  Vec3 bottom = Vec3::Zero(), top = Vec3::Zero();
  for (std::size_t el = 0; el < e.size(); ++el) {
    if (e.motion[el] == Motion::free) {
      unbalanced += unbalanced_magnitude(e.force[el], e.torque[el], e.radius[el]);
      ++free_count;
    } else if (e.motion[el] == Motion::grip_bottom) {
      bottom += e.force[el];
    } else if (e.motion[el] == Motion::grip_top) {
      top += e.force[el];
    }
  }
  s.measures.grip_force_bottom = bottom;
  s.measures.grip_force_top = top;
  const Bonds& B = s.bonds;
  for (std::size_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::intact) {
      bond_force += B.force_j[b].norm();
      ++intact;
    }
  s.measures.mean_unbalanced_force = free_count ? unbalanced / static_cast<double>(free_count) : 0.0;
  s.measures.mean_bond_force = intact ? bond_force / static_cast<double>(intact) : 0.0;
}

namespace {

// Local and viscous damping of one free element's resultant force and moment, in place.
inline void damp_element(Elements& e, std::size_t el, double alpha, double viscous) {
  Vec3 f = e.force[el], t = e.torque[el];
  if (viscous > 0) {
    f -= viscous * e.v[el] / e.inv_mass[el];
    t -= viscous * e.omega[el] / e.inv_inertia[el];
  }
  e.force[el] = damped_force(f, e.v[el], alpha);
  e.torque[el] = damped_force(t, e.omega[el], alpha);
}

}  // namespace

void damp_forces(System& s) {
  Elements& e = s.elements;
  const double alpha = s.model.damping.local, viscous = s.model.damping.viscous;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    if (e.motion[el] == Motion::free) damp_element(e, el, alpha, viscous);
  }
}

void damp_and_half_kick(System& s) {
  Elements& e = s.elements;
  const double alpha = s.model.damping.local, viscous = s.model.damping.viscous;
  const double h = 0.5 * s.dt;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    if (e.motion[el] != Motion::free) continue;
    damp_element(e, el, alpha, viscous);
    e.v[el] += h * e.inv_mass[el] * e.force[el];
    e.omega[el] += h * e.inv_inertia[el] * e.torque[el];
  }
}

void half_kick_and_drift(System& s) {
  Elements& e = s.elements;
  const double h = 0.5 * s.dt, dt = s.dt;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    if (e.motion[el] == Motion::free) {
      e.v[el] += h * e.inv_mass[el] * e.force[el];
      e.omega[el] += h * e.inv_inertia[el] * e.torque[el];
    }
    e.x[el] += dt * e.v[el];
  }
}

void collect_bond_events(System& s) {
  s.bond_events.flagged.clear();
  const auto& failing = s.bonds.failing;
  for (std::uint32_t b = 0; b < failing.size(); ++b)
    if (failing[b]) s.bond_events.flagged.push_back(b);
}

void collect_rewiring_pairs(System& s) {
  s.rewiring.new_pairs.clear();
  for_each_pair(s.elements.x, bonding_cutoff(s), s.cell,
                [&](std::uint32_t i, std::uint32_t j, const Vec3& branch, const std::array<std::int8_t, 3>& image) {
                  if (within_bonding_gap(s, i, j, branch) && find_bond(s, i, j) == no_bond)
                    s.rewiring.new_pairs.push_back({i, j, image});
                });
  sort_pairs(s.rewiring.new_pairs);
}

namespace {
double element_kinetic_energy(const Elements& e, std::size_t el) {
  return 0.5 * (e.v[el].squaredNorm() / e.inv_mass[el] + e.omega[el].squaredNorm() / e.inv_inertia[el]);
}
}  // namespace

double kinetic_energy(const System& s) {
  const Elements& e = s.elements;
  double k = 0;
  for (std::size_t el = 0; el < e.size(); ++el) k += element_kinetic_energy(e, el);
  return k;
}

double free_kinetic_energy(const System& s) {
  const Elements& e = s.elements;
  double k = 0;
  for (std::size_t el = 0; el < e.size(); ++el)
    if (e.motion[el] == Motion::free) k += element_kinetic_energy(e, el);
  return k;
}

double bond_energy(const System& s) {
  const Bonds& B = s.bonds;
  double u = 0;
  for (std::uint32_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::intact) u += parallel_bond_energy(bond_params(s, b), bond_state(s, b));
  return u;
}

}  // namespace demcp::backend
