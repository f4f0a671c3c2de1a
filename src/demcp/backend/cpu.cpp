// SPDX-License-Identifier: MIT
#include "demcp/backend/cpu.hpp"

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/dynamics/integrator.hpp"

namespace demcp::cpu {

namespace {
ParallelBondParams bond_params(const System& s, std::size_t b) {
  return {s.bonds.kn[b], s.bonds.ks[b], s.bonds.radius[b], s.model.bond.moment_factor,
          s.model.bond.moment_contribution};
}
ParallelBondState bond_state(const Bonds& B, std::size_t b) {
  return {B.rest_length[b], B.fn[b], B.fs[b], B.mt[b], B.mb[b], B.slip[b]};
}
}  // namespace

void evaluate_bonds(System& s) {
  Bonds& B = s.bonds;
  const Elements& e = s.elements;
  const double dt = s.dt;
  const StrengthRules rules = s.model.bond.rules;
  const auto n = static_cast<std::ptrdiff_t>(B.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t bi = 0; bi < n; ++bi) {
    const auto b = static_cast<std::size_t>(bi);
    if (B.state[b] != BondState::intact) {
      B.force_j[b] = B.torque_i[b] = B.torque_j[b] = Vec3::Zero();
      continue;
    }
    const std::uint32_t i = B.i[b], j = B.j[b];
    ParallelBondInput in;
    in.branch = bond_branch(s, static_cast<std::uint32_t>(b));
    in.branch_prev = B.branch_prev[b];
    in.dtheta_i = e.omega[i] * dt;
    in.dtheta_j = e.omega[j] * dt;
    in.radius_i = e.radius[i];
    in.radius_j = e.radius[j];
    const ParallelBondOutput out = evaluate_parallel_bond(bond_params(s, b), bond_state(B, b), in);
    B.fn[b] = out.next.fn;
    B.fs[b] = out.next.fs;
    B.mt[b] = out.next.mt;
    B.mb[b] = out.next.mb;
    B.slip[b] = out.next.slip;
    B.branch_prev[b] = in.branch;
    B.force_j[b] = out.force_j;
    B.torque_i[b] = out.torque_i;
    B.torque_j[b] = out.torque_j;
    const double area = bond_section(B.radius[b]).area;
    B.failing[b] = static_cast<std::uint8_t>(
        failure_mode(rules, out.sigma, out.tau, out.next.fn / area, B.tensile_strength[b], B.shear_strength[b]));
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
        f += B.force_j[b];
        t += B.torque_j[b];
      } else {
        f -= B.force_j[b];
        t += B.torque_i[b];
      }
    }
    e.force[el] = f;
    e.torque[el] = t;
  }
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
  for (std::size_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::intact) u += parallel_bond_energy(bond_params(s, b), bond_state(B, b));
  return u;
}

}  // namespace demcp::cpu
