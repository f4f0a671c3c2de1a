// SPDX-License-Identifier: MIT
#include "demcp/bonds/events.hpp"

#include <algorithm>
#include <cmath>

#include "demcp/bonds/failure.hpp"
#include "demcp/bonds/manybody_reference.hpp"
#include "demcp/bonds/network.hpp"

namespace demcp {

namespace {

Vec3 bond_centre(const System& s, std::uint32_t b) {
  const Vec3 branch = bond_branch(s, b);
  const double l = branch.norm();
  const double ri = s.elements.radius[s.bonds.i[b]], rj = s.elements.radius[s.bonds.j[b]];
  return s.elements.x[s.bonds.i[b]] + branch * ((ri + 0.5 * (l - ri - rj)) / l);
}

// The separation d as its nearest periodic image, given the inverse cell matrix: the shortest one for
// the cells demcp builds, whose cell vectors are orthogonal or nearly so. Open cells leave it as it is.
Vec3 nearest_image(const Cell& cell, const Mat3& H_inv, const Vec3& d) {
  if (!cell.periodic) return d;
  const Vec3 fraction = H_inv * d;
  return d - cell.H * Vec3(std::nearbyint(fraction[0]), std::nearbyint(fraction[1]), std::nearbyint(fraction[2]));
}

// A fresh stamp value marks "visited" without clearing the scratch arrays each time.
std::uint32_t next_stamp(System& s) {
  if (s.bond_events.visit_stamp.size() < s.bonds.size()) s.bond_events.visit_stamp.resize(s.bonds.size(), 0);
  if (s.bond_events.element_stamp.size() < s.elements.size()) s.bond_events.element_stamp.resize(s.elements.size(), 0);
  if (++s.bond_events.stamp == 0) {
    std::fill(s.bond_events.visit_stamp.begin(), s.bond_events.visit_stamp.end(), 0);
    std::fill(s.bond_events.element_stamp.begin(), s.bond_events.element_stamp.end(), 0);
    s.bond_events.stamp = 1;
  }
  return s.bond_events.stamp;
}

void harden(System& s, std::uint32_t b, double h) {
  if (s.bonds.state[b] != BondState::intact) return;
  double& strength = s.bonds.shear_strength[b];
  strength = hardened_strength(strength, h, s.model.hardening.saturation_strength);
}

template <class Visit>
void for_each_bond_of(const System& s, std::uint32_t element, Visit&& visit) {
  for (std::uint32_t k = s.adjacency.offset[element]; k < s.adjacency.offset[element + 1]; ++k)
    visit(s.adjacency.entries[k] >> 1);
}

}  // namespace

PackingScale packing_scale(const Elements& e) {
  PackingScale scale{0.0, 0.0};
  for (double r : e.radius) {
    scale.mean_diameter += 2 * r;
    scale.max_radius = std::max(scale.max_radius, r);
  }
  scale.mean_diameter /= static_cast<double>(std::max<std::size_t>(e.size(), 1));
  return scale;
}

void harden_around(System& s, std::uint32_t b, const PackingScale& scale) {
  const HardeningModel& h = s.model.hardening;
  const Bonds& B = s.bonds;
  switch (h.scheme) {
    case HardeningScheme::none:
      return;
    case HardeningScheme::self:
      harden(s, b, h.self_increment);
      return;
    case HardeningScheme::neighbour:
    case HardeningScheme::next_nearest: {
      const std::uint32_t stamp = next_stamp(s);
      s.bond_events.visit_stamp[b] = stamp;
      harden(s, b, h.self_increment);
      // First shell: bonds sharing an element with b; second shell: sharing one with a first-shell bond.
      std::uint32_t first[2] = {B.i[b], B.j[b]};
      std::vector<std::uint32_t>& ring = s.bond_events.walk;
      ring.clear();
      for (std::uint32_t e : first)
        for_each_bond_of(s, e, [&](std::uint32_t c) {
          if (s.bond_events.visit_stamp[c] != stamp) {
            s.bond_events.visit_stamp[c] = stamp;
            ring.push_back(c);
          }
        });
      const std::size_t first_count = ring.size();
      if (h.scheme == HardeningScheme::next_nearest)
        for (std::size_t k = 0; k < first_count; ++k)
          for (std::uint32_t e : {B.i[ring[k]], B.j[ring[k]]})
            for_each_bond_of(s, e, [&](std::uint32_t c) {
              if (s.bond_events.visit_stamp[c] != stamp) {
                s.bond_events.visit_stamp[c] = stamp;
                ring.push_back(c);
              }
            });
      for (std::uint32_t c : ring) harden(s, c, h.neighbour_increment);
      return;
    }
    case HardeningScheme::exponential: {
      const Elements& e = s.elements;
      const double mean_diameter = scale.mean_diameter, r_max = scale.max_radius;
      const double reach = exponential_hardening_reach(h.h0, h.alpha, mean_diameter, h.cutoff);
      const Vec3 centre = bond_centre(s, b);
      // Distances in a periodic cell are to the nearest image (bond centres and elements lie anywhere).
      const Mat3 H_inv = s.cell.periodic ? Mat3(s.cell.H.inverse()) : Mat3::Identity();
      const auto distance = [&](const Vec3& x) { return nearest_image(s.cell, H_inv, x - centre).norm(); };
      const std::uint32_t stamp = next_stamp(s);
      // Walk the element graph outwards from b's elements, keeping elements that can carry a bond
      // centre within reach; harden each bond met once.
      std::vector<std::uint32_t>& frontier = s.bond_events.walk;
      frontier.assign({B.i[b], B.j[b]});
      for (std::uint32_t el : frontier) s.bond_events.element_stamp[el] = stamp;
      for (std::size_t k = 0; k < frontier.size(); ++k) {
        for_each_bond_of(s, frontier[k], [&](std::uint32_t c) {
          if (s.bond_events.visit_stamp[c] != stamp) {
            s.bond_events.visit_stamp[c] = stamp;
            const double d = c == b ? 0.0 : distance(bond_centre(s, c));
            harden(s, c, exponential_hardening(h.h0, h.alpha, d, mean_diameter, h.cutoff));
          }
          for (std::uint32_t other : {B.i[c], B.j[c]}) {
            if (s.bond_events.element_stamp[other] == stamp) continue;
            s.bond_events.element_stamp[other] = stamp;
            if (distance(e.x[other]) <= reach + 2 * r_max) frontier.push_back(other);
          }
        });
      }
      return;
    }
  }
}

void apply_bond_events(System& s) {
  Bonds& B = s.bonds;
  const Elements& e = s.elements;
  const BondModel& bm = s.model.bond;
  if (s.bond_events.flagged.empty()) return;
  // Once per batch, not per event: a pass over all elements per re-formed bond was a fifth of a run's time.
  const PackingScale scale =
      s.model.hardening.scheme == HardeningScheme::exponential ? packing_scale(e) : PackingScale{0.0, 0.0};
  for (std::uint32_t b : s.bond_events.flagged) {
    const auto mode = static_cast<FailureMode>(B.failing[b]);
    B.failing[b] = 0;
    if (mode == FailureMode::tension) ++s.counters.broken_tension;
    else ++s.counters.broken_shear;
    const double ri = e.radius[B.i[b]], rj = e.radius[B.j[b]];
    const double opening = bond_branch(s, b).norm() - ri - rj - B.gap0[b];
    // The many-body term's reference of b changes either way (its ref_branch, or b drops out).
    if (s.model.manybody.type != ManyBodyType::none) s.manybody.changed.push_back(b);
    if (bm.reform && may_reform(opening, B.slip[b].norm(), bm.reform_limit * 0.5 * (ri + rj))) {
      reset_bond(s, b);
      set_manybody_reference(s, b);
      if (B.times_reformed[b] < 0xffff) ++B.times_reformed[b];
      ++s.counters.reformed;
      harden_around(s, b, scale);
    } else {
      B.state[b] = BondState::failed;
      B.fs[b] = Vec3::Zero();
      B.mt[b] = 0;
      B.mb[b] = Vec3::Zero();
      ++s.counters.failed_permanently;
    }
  }
  s.bond_events.flagged.clear();
}

}  // namespace demcp
