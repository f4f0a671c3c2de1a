// SPDX-License-Identifier: MIT
#include "demcp/backend/cpu.hpp"

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/dynamics/integrator.hpp"

namespace demcp::cpu {

namespace {
ParallelBondParams bond_params(const System& s, std::uint32_t b) {
  return {s.bonds.kn[b], s.bonds.ks[b], bond_radius(s, b), s.model.bond.moment_factor,
          s.model.bond.moment_contribution};
}
// Component-wise choice (not a ternary on vectors, which the compiler keeps as a branch).
Vec3 select(bool keep_first, const Vec3& a, const Vec3& b) {
  return {keep_first ? a.x() : b.x(), keep_first ? a.y() : b.y(), keep_first ? a.z() : b.z()};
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
  // One body for all bonds, intact or not: a failed bond's history is kept and its outputs are zero.
  // (GCC still does not vectorise this loop: the Eigen temporaries and these selects keep it scalar;
  // docs/performance.md, proposal 3.)
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t b = 0; b < n; ++b) {
    const bool intact = state[b] == BondState::intact;
    const std::uint32_t i = bi_[b], j = bj_[b];
    ParallelBondInput in;
    // x_j - x_i plus the periodic image shift (zero in an open cell: no branch in the loop).
    in.branch = x[j] - x[i] + H * Vec3(image[b][0], image[b][1], image[b][2]);
    in.branch_prev = branch_prev[b];
    in.dtheta_i = omega[i] * dt;
    in.dtheta_j = omega[j] * dt;
    in.radius_i = radius[i];
    in.radius_j = radius[j];
    const ParallelBondParams p{kn[b], ks[b], bond_radius(radius_multiplier, radius[i], radius[j]), moment_factor, beta};
    // The normal force is not history (total form): the kernel neither reads nor stores it.
    const ParallelBondState st{rest_length[b], 0.0, fs[b], mt[b], mb[b], slip[b]};
    const ParallelBondOutput out = evaluate_parallel_bond(p, st, in);
    const FailureMode mode = failure_mode(rules, out.sigma, out.tau, out.normal_stress, tensile[b], cohesion[b]);
    fs[b] = select(intact, out.next.fs, st.fs);
    mt[b] = intact ? out.next.mt : st.mt;
    mb[b] = select(intact, out.next.mb, st.mb);
    slip[b] = select(intact, out.next.slip, st.slip);
    branch_prev[b] = select(intact, in.branch, in.branch_prev);
    force_j[b] = select(intact, out.force_j, Vec3::Zero());
    torque_i[b] = select(intact, out.torque_i, Vec3::Zero());
    failing[b] = intact ? static_cast<std::uint8_t>(mode) : std::uint8_t{0};
  }
}

void gather_forces(System& s) {
  Elements& e = s.elements;
  const Bonds& B = s.bonds;
  const BondAdjacency& adj = s.adjacency;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k) {
      const std::uint32_t entry = adj.entries[k];
      const std::uint32_t b = entry >> 1;
      if (entry & 1u) {
        // branch_prev is the branch of this evaluation (a failed bond's force and torque are zero).
        f += B.force_j[b];
        t += torque_on_j(B.torque_i[b], B.branch_prev[b], B.force_j[b]);
      } else {
        f -= B.force_j[b];
        t += B.torque_i[b];
      }
    }
    e.force[el] = f;
    e.torque[el] = t;
  }
  gather_manybody_forces(s);
  if (s.model.contact.enabled) gather_contact_forces(s);
  // Grip reactions: a serial sum in element order (deterministic).
  Vec3 bottom = Vec3::Zero(), top = Vec3::Zero();
  for (std::size_t el = 0; el < e.size(); ++el) {
    if (e.motion[el] == Motion::grip_bottom) bottom += e.force[el];
    else if (e.motion[el] == Motion::grip_top) top += e.force[el];
  }
  s.measures.grip_force_bottom = bottom;
  s.measures.grip_force_top = top;
}

void damp_forces(System& s, bool measure) {
  Elements& e = s.elements;
  const double alpha = s.model.damping.local;
  const double viscous = s.model.damping.viscous;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
  if (measure) {
    // Serial sums in index order, so the reported figures are the same bits for any thread count.
    double unbalanced = 0, bond_force = 0;
    std::size_t free_count = 0, intact = 0;
    for (std::size_t el = 0; el < e.size(); ++el)
      if (e.motion[el] == Motion::free) {
        unbalanced += e.force[el].norm();
        ++free_count;
      }
    const Bonds& B = s.bonds;
    for (std::size_t b = 0; b < B.size(); ++b)
      if (B.state[b] == BondState::intact) {
        bond_force += B.force_j[b].norm();
        ++intact;
      }
    s.measures.mean_unbalanced_force = free_count ? unbalanced / static_cast<double>(free_count) : 0.0;
    s.measures.mean_bond_force = intact ? bond_force / static_cast<double>(intact) : 0.0;
  }
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    if (e.motion[el] != Motion::free) continue;
    Vec3 f = e.force[el], t = e.torque[el];
    if (viscous > 0) {
      f -= viscous * e.v[el] / e.inv_mass[el];
      t -= viscous * e.omega[el] / e.inv_inertia[el];
    }
    e.force[el] = damped_force(f, e.v[el], alpha);
    e.torque[el] = damped_force(t, e.omega[el], alpha);
  }
}

void half_kick(System& s) {
  Elements& e = s.elements;
  const double h = 0.5 * s.dt;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    if (e.motion[el] != Motion::free) continue;
    e.v[el] += h * e.inv_mass[el] * e.force[el];
    e.omega[el] += h * e.inv_inertia[el] * e.torque[el];
  }
}

void drift(System& s) {
  Elements& e = s.elements;
  const double dt = s.dt;
  const auto n = static_cast<std::ptrdiff_t>(e.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t ei = 0; ei < n; ++ei) {
    const auto el = static_cast<std::size_t>(ei);
    e.x[el] += dt * e.v[el];
  }
}

void collect_bond_events(System& s) {
  s.events.clear();
  const auto& failing = s.bonds.failing;
  for (std::uint32_t b = 0; b < failing.size(); ++b)
    if (failing[b]) s.events.push_back(b);
}

void collect_rewiring_pairs(System& s) {
  s.new_pairs.clear();
  for_each_pair(s.elements.x, bonding_cutoff(s), s.cell,
                [&](std::uint32_t i, std::uint32_t j, const Vec3& branch, const std::array<std::int8_t, 3>& image) {
                  if (within_bonding_gap(s, i, j, branch) && find_bond(s, i, j) == no_bond)
                    s.new_pairs.push_back({i, j, image});
                });
  sort_pairs(s.new_pairs);
}

double kinetic_energy(const System& s) {
  const Elements& e = s.elements;
  double k = 0;
  for (std::size_t el = 0; el < e.size(); ++el)
    k += 0.5 * (e.v[el].squaredNorm() / e.inv_mass[el] + e.omega[el].squaredNorm() / e.inv_inertia[el]);
  return k;
}

double bond_energy(const System& s) {
  const Bonds& B = s.bonds;
  double u = 0;
  for (std::uint32_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::intact) u += parallel_bond_energy(bond_params(s, b), bond_state(s, b));
  return u;
}

}  // namespace demcp::cpu
