// SPDX-License-Identifier: MIT
#include "demcp/dynamics/step.hpp"

#include <algorithm>
#include <cmath>

#include "demcp/backend/backend.hpp"
#include "demcp/bonds/bond_end.hpp"
#include "demcp/bonds/contact.hpp"
#include "demcp/bonds/events.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/bonds/rewiring.hpp"

namespace demcp {

void accumulate_forces(System& s) {
  backend::evaluate_bonds(s);     // bond springs and failure criteria, per bond
  backend::evaluate_manybody(s);  // local-strain term: per element, its forces on its neighbours
  if (s.model.contact.enabled) backend::evaluate_contacts(s);  // compression-only contact of unbonded pairs
  backend::gather_forces(s);      // resultant force and moment per element (bonds, term, contacts)
}

void evaluate_forces(System& s, bool measure) {
  accumulate_forces(s);
  if (measure) backend::measure_balance(s);
  backend::damp_forces(s);  // local and viscous damping on free elements
}

void step(System& s, bool measure) {
  backend::half_kick_and_drift(s);  // 1. v(t) -> v(t + dt/2); 2. x(t) -> x(t + dt), grips at their prescribed velocity
  accumulate_forces(s);             // 3-4. forces at t + dt
  if (measure) backend::measure_balance(s);  // grip reactions, unbalanced-force ratio (undamped resultants)
  backend::damp_and_half_kick(s);   // 5. local damping (with v(t + dt/2)); 6. v(t + dt/2) -> v(t + dt)
  backend::collect_bond_events(s);  // 7. bonds over their strength, in id order
  apply_bond_events(s);             // 8. break, reform or fail for good; harden
  if (s.model.bond.rewiring && (s.step + 1) % static_cast<std::uint64_t>(s.model.bond.rewiring_interval) == 0) {
    backend::collect_rewiring_pairs(s);  // 9. unbonded pairs within the bonding gap, every rewiring_interval steps
    const auto first_new = static_cast<std::uint32_t>(s.bonds.size());
    if (create_rewired_bonds(s) > 0)  // 10. new stress-free bonds, in pair order
      limit_timestep_to_new_bonds(s, first_new);  // the elements they join are stiffer now
  }
  s.time += s.dt;
  ++s.step;
}

namespace {

// One bond's stiffness at one of its ends, per axis (the diagonal of its 3×3 stiffness), added to
// k_tr (N/m) and k_rot (N m/rad). An intact bond adds its springs; with contact on, its normal spring
// is at least the contact's, which takes over when the bond fails (a failed bond's pair adds the
// contact alone): a step stable for the bonds stays stable once they break and the pairs touch.
void add_bond_stiffness(const System& s, const BondEnd& end, Vec3& k_tr, Vec3& k_rot) {
  const Elements& e = s.elements;
  const Bonds& B = s.bonds;
  const std::uint32_t b = end.bond;
  const bool intact = B.state[b] == BondState::intact;
  const bool contact = s.model.contact.enabled;
  if (!intact && !contact) return;
  const Vec3 n2 = end.n.cwiseProduct(end.n);
  if (!intact) {
    k_tr += contact_stiffness(s.model.contact.modulus, e.radius[B.i[b]], e.radius[B.j[b]]) * n2;
    return;
  }
  const double mf = s.model.bond.moment_factor;
  const Vec3 t2 = Vec3::Ones() - n2;
  const BondSection& sec = end.section;
  double kn = B.kn[b] * sec.area;
  const double ks = B.ks[b] * sec.area;
  if (contact) kn = std::max(kn, contact_stiffness(s.model.contact.modulus, e.radius[B.i[b]], e.radius[B.j[b]]));
  const double k_bend = mf * B.kn[b] * sec.inertia, k_twist = mf * B.ks[b] * sec.polar;
  k_tr += kn * n2 + ks * t2;
  k_rot += (ks * end.arm * end.arm + k_bend) * t2 + k_twist * n2;
}

// √2 min(√(m/K_tr), √(I/K_rot)) of one element (infinite without stiffness).
double element_step(const Elements& e, std::size_t el, double kt, double kr) {
  double dt = INFINITY;
  if (kt > 0) dt = std::min(dt, std::sqrt(1.0 / (e.inv_mass[el] * kt)));
  if (kr > 0) dt = std::min(dt, std::sqrt(1.0 / (e.inv_inertia[el] * kr)));
  return std::sqrt(2.0) * dt;
}

}  // namespace

double critical_timestep(const System& s) {
  const Elements& e = s.elements;
  std::vector<Vec3> k_tr(e.size(), Vec3::Zero()), k_rot(e.size(), Vec3::Zero());
  for_each_bond_end(s, s.model.contact.enabled, [&](const BondEnd& end) {
    add_bond_stiffness(s, end, k_tr[end.element], k_rot[end.element]);
  });
  std::vector<double> k_manybody(e.size(), 0.0);
  backend::add_manybody_stiffness(s, k_manybody);
  double dt = INFINITY;
  for (std::size_t el = 0; el < e.size(); ++el) {
    if (e.motion[el] != Motion::free) continue;
    dt = std::min(dt, element_step(e, el, k_tr[el].maxCoeff() + k_manybody[el], k_rot[el].maxCoeff()));
  }
  return dt;
}

double element_critical_timestep(const System& s, std::uint32_t el) {
  Vec3 k_tr = Vec3::Zero(), k_rot = Vec3::Zero();
  const BondAdjacency& adj = s.adjacency;
  for (std::uint32_t k = adj.offset[el]; k < adj.offset[el + 1]; ++k)
    add_bond_stiffness(s, bond_end(s, adj.entries[k] >> 1, el), k_tr, k_rot);
  return element_step(s.elements, el, k_tr.maxCoeff(), k_rot.maxCoeff());
}

void limit_timestep_to_new_bonds(System& s, std::uint32_t first_new_bond) {
  if (!(s.dt_fraction > 0)) return;
  const Bonds& B = s.bonds;
  for (std::uint32_t b = first_new_bond; b < B.size(); ++b)
    for (std::uint32_t el : {B.i[b], B.j[b]})
      if (s.elements.motion[el] == Motion::free)
        s.dt = std::min(s.dt, s.dt_fraction * element_critical_timestep(s, el));
}

}  // namespace demcp
