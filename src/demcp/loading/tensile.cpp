// SPDX-License-Identifier: MIT
#include "demcp/loading/tensile.hpp"

#include <algorithm>
#include <cmath>

#include "demcp/util/error.hpp"

namespace demcp {

namespace {
double mean_z(const System& s, const std::vector<std::uint32_t>& ids) {
  double z = 0;
  for (std::uint32_t e : ids) z += s.elements.x[e].z();
  return ids.empty() ? 0.0 : z / static_cast<double>(ids.size());
}

// The mean (x, y) of the elements `ids` at positions x (z = 0).
Vec3 centre_xy(const std::vector<Vec3>& x, const std::vector<std::uint32_t>& ids) {
  double cx = 0, cy = 0;
  for (std::uint32_t e : ids) {
    cx += x[e].x();
    cy += x[e].y();
  }
  const double n = ids.empty() ? 1.0 : static_cast<double>(ids.size());
  return {cx / n, cy / n, 0.0};
}
}  // namespace

TensileRig setup_tensile(System& s, const SpecimenGeometry& g, double velocity, double grip_hold, double ramp_time) {
  TensileRig rig;
  rig.velocity = velocity;
  rig.ramp_time = ramp_time;
  rig.area = g.gauge_area();
  Elements& e = s.elements;
  double z_lo = 1e300, z_hi = -1e300, r_max = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    z_lo = std::min(z_lo, e.x[k].z());
    z_hi = std::max(z_hi, e.x[k].z());
    r_max = std::max(r_max, e.radius[k]);
  }
  // Extensometer marks inside the parallel length: 80 % of the gauge for a dog-bone, half the length otherwise.
  const double mark = g.shape == SpecimenShape::dogbone ? 0.4 * g.gauge_length : 0.25 * (z_hi - z_lo);
  for (std::uint32_t k = 0; k < e.size(); ++k) {
    const double z = e.x[k].z();
    if (z >= z_hi - grip_hold) {
      e.motion[k] = Motion::grip_top;
      rig.grip_top.push_back(k);
    } else if (z <= z_lo + grip_hold) {
      e.motion[k] = Motion::grip_bottom;
      rig.grip_bottom.push_back(k);
    } else {
      e.motion[k] = Motion::free;
    }
    if (std::abs(z - mark) < r_max) rig.marker_high.push_back(k);
    if (std::abs(z + mark) < r_max) rig.marker_low.push_back(k);
  }
  if (rig.grip_top.empty() || rig.grip_bottom.empty())
    throw InputError("key 'loading.grip_hold_length': no elements in a grip region; make it longer");
  if (rig.marker_low.empty() || rig.marker_high.empty())
    throw InputError("key 'specimen.gauge_length': the extensometer slices contain no elements");
  for (std::uint32_t k : rig.grip_top) e.omega[k] = Vec3::Zero();
  for (std::uint32_t k : rig.grip_bottom) e.omega[k] = Vec3::Zero();
  drive_grips(s, rig);
  rig.grip_gap0 = mean_z(s, rig.grip_top) - mean_z(s, rig.grip_bottom);
  rig.gauge0 = mean_z(s, rig.marker_high) - mean_z(s, rig.marker_low);
  return rig;
}

double grip_direction(const TensileRig& rig, double t) {
  const GripTurn& g = rig.turn;
  if (g.from == g.to || t >= g.since + rig.ramp_time) return g.to;
  const double phase = std::max(0.0, t - g.since) / rig.ramp_time;
  return g.to + (g.from - g.to) * 0.5 * (1.0 + std::cos(M_PI * phase));
}

void turn_grips(TensileRig& rig, double t, double to) { rig.turn = {.since = t, .from = grip_direction(rig, t), .to = to}; }

double grip_speed(const TensileRig& rig, double t) {
  const double direction = grip_direction(rig, t);
  if (t >= rig.ramp_time) return rig.velocity * direction;
  return rig.velocity * 0.5 * (1.0 - std::cos(M_PI * t / rig.ramp_time)) * direction;
}

void drive_grips(System& s, const TensileRig& rig) {
  // Velocity at mid-step, so the drift moves each grip by exactly the integral of the ramp to O(dt³).
  const double v = grip_speed(rig, s.time + 0.5 * s.dt);
  for (std::uint32_t k : rig.grip_top) s.elements.v[k] = Vec3(0, 0, v);
  for (std::uint32_t k : rig.grip_bottom) s.elements.v[k] = Vec3(0, 0, -v);
}

TensileReading static_tensile_reading(const System& reference, const TensileRig& rig, double grip_strain,
                                      const StaticSettings& settings) {
  System s = reference;
  s.model.bond.rules.break_in_tension = s.model.bond.rules.break_in_shear = false;
  s.model.bond.rewiring = false;
  const double middle = 0.5 * (mean_z(s, rig.grip_top) + mean_z(s, rig.grip_bottom));
  for (Vec3& x : s.elements.x) x.z() = middle + (x.z() - middle) * (1.0 + grip_strain);
  solve_static(s, settings);
  return read_tensile(s, rig);
}

LateralGauge lateral_gauge(const System& s, const TensileRig& rig, bool round) {
  const std::vector<Vec3>& x0 = s.elements.x_ref;
  double z_lo = 0, z_hi = 0;
  for (std::uint32_t e : rig.marker_low) z_lo += x0[e].z();
  for (std::uint32_t e : rig.marker_high) z_hi += x0[e].z();
  z_lo /= static_cast<double>(rig.marker_low.size());
  z_hi /= static_cast<double>(rig.marker_high.size());
  std::vector<std::uint32_t> gauge;
  double radius_sum = 0;
  for (std::uint32_t k = 0; k < s.elements.size(); ++k) {
    if (x0[k].z() < z_lo || x0[k].z() > z_hi) continue;
    gauge.push_back(k);
    radius_sum += s.elements.radius[k];
  }
  if (gauge.empty()) throw InputError("key 'specimen.gauge_length': no element lies between the extensometer's markers");
  const double diameter = 2.0 * radius_sum / static_cast<double>(gauge.size());
  const Vec3 axis = centre_xy(x0, gauge);
  const double cx = axis.x(), cy = axis.y();
  // The outer extent of the section: its largest radial distance, or for a box its half widths.
  double r_out = 0, hx = 0, hy = 0;
  for (std::uint32_t k : gauge) {
    const double dx = x0[k].x() - cx, dy = x0[k].y() - cy;
    r_out = std::max(r_out, std::hypot(dx, dy));
    hx = std::max(hx, std::abs(dx));
    hy = std::max(hy, std::abs(dy));
  }
  LateralGauge g;
  for (std::uint32_t k : gauge) {
    const double dx = x0[k].x() - cx, dy = x0[k].y() - cy;
    const bool outer = round ? std::hypot(dx, dy) >= r_out - diameter
                             : std::max(std::abs(dx) - hx, std::abs(dy) - hy) >= -diameter;
    if (outer && std::hypot(dx, dy) > 0) g.ids.push_back(k);  // an element on the axis has no radial strain
  }
  // Offsets from the surface elements' own centre, as lateral_strain measures them.
  const Vec3 c0 = centre_xy(x0, g.ids);
  for (std::uint32_t k : g.ids) g.rho0.push_back(std::hypot(x0[k].x() - c0.x(), x0[k].y() - c0.y()));
  return g;
}

double lateral_strain(const System& s, const LateralGauge& g) {
  if (g.ids.empty()) return 0;
  const Vec3 c = centre_xy(s.elements.x, g.ids);
  double sum = 0;
  for (std::size_t k = 0; k < g.ids.size(); ++k) {
    const Vec3& x = s.elements.x[g.ids[k]];
    sum += std::hypot(x.x() - c.x(), x.y() - c.y()) / g.rho0[k] - 1.0;
  }
  return sum / static_cast<double>(g.ids.size());
}

TensileReading read_tensile(const System& s, const TensileRig& rig) {
  TensileReading r;
  r.grip_strain = (mean_z(s, rig.grip_top) - mean_z(s, rig.grip_bottom)) / rig.grip_gap0 - 1.0;
  r.strain = (mean_z(s, rig.marker_high) - mean_z(s, rig.marker_low)) / rig.gauge0 - 1.0;
  // The bonds pull the top grip down and the bottom grip up; the machine's reaction is their opposite.
  r.stress = 0.5 * (s.measures.grip_force_bottom.z() - s.measures.grip_force_top.z()) / rig.area;
  return r;
}

}  // namespace demcp
