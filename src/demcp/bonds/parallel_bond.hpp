// SPDX-License-Identifier: MIT
// The linear parallel bond (Potyondy & Cundall 2004; MODEL.md §3, PAPER_NOTES.md §1.2):
// normal, shear, twist and bend springs between two spheres, with rim stresses for failure.
// Normal force uses the total form F_n = k̄n A (l - l_rest) (exact, no drift); shear force and the
// moments are incremental, with the stored vectors carried along with the rotating bond frame.
// Sign conventions: n points from i to j; tension positive; forces and moments are those on j.
#pragma once
#include <algorithm>
#include <cmath>

#include "demcp/core/math.hpp"

namespace demcp {

struct BondSection {
  double area, inertia, polar;  // A = πR̄², I = πR̄⁴/4, J = πR̄⁴/2
};

inline BondSection bond_section(double radius) {
  const double r2 = radius * radius;
  const double area = M_PI * r2;
  return {area, 0.25 * area * r2, 0.5 * area * r2};
}

// Bond radius R̄ = λ̄ min(Ri, Rj) (MODEL.md §3).
inline double bond_radius(double multiplier, double radius_i, double radius_j) {
  return multiplier * std::min(radius_i, radius_j);
}

// Total-form normal force, tension positive: k̄n A (l - l_rest).
inline double bond_normal_force(double kn, double area, double length, double rest_length) {
  return kn * area * (length - rest_length);
}

// The torque on j from the torque on i: the bond's forces and moments are balanced, and the lever
// arms of the two ends add up to the branch, so torque_i + torque_j + branch x force_j = 0.
inline Vec3 torque_on_j(const Vec3& torque_i, const Vec3& branch, const Vec3& force_j) {
  return -torque_i - branch.cross(force_j);
}

struct ParallelBondParams {
  double kn, ks;           // per-area stiffness (Pa/m)
  double radius;           // bond radius (m)
  double moment_factor;    // multiplier on the bend and twist stiffness (1 = PFC)
  double moment_contribution;  // β̄ in the rim stresses
};

struct ParallelBondState {
  double rest_length;
  double fn;
  Vec3 fs;
  double mt;
  Vec3 mb;
  Vec3 slip;
};

struct ParallelBondInput {
  Vec3 branch;       // x_j - x_i now
  Vec3 branch_prev;  // x_j - x_i at the last evaluation
  Vec3 dtheta_i, dtheta_j;  // rotation increments of i and j since the last evaluation (rad)
  double radius_i, radius_j;
};

struct ParallelBondOutput {
  ParallelBondState next;
  Vec3 force_j;
  Vec3 torque_i, torque_j;
  double sigma, tau;     // rim stresses (Pa)
  double normal_stress;  // F_n / A (Pa), for the friction term of the shear limit
};

// Carrying the stored in-plane vectors (shear force, bending moment, slip) with the bond frame.
// They lie in the plane normal to the previous direction u; tilting it onto the new direction w is
// the Rodrigues rotation u -> w, which for such v reduces to v - (w.v)/(1 + u.w) (u + w). One tilt
// serves the three vectors of a bond. The guard keeps an antiparallel flip (impossible within one
// step) finite instead of dividing by zero.
struct Tilt {
  Vec3 w, u_plus_w;
  double inv_one_plus_cos;
};
inline Tilt tilt_between(const Vec3& u, const Vec3& w) { return {w, u + w, 1.0 / std::max(1.0 + u.dot(w), 1e-12)}; }
inline Vec3 tilt_in_plane(const Vec3& v, const Tilt& t) {
  return v - (t.w.dot(v) * t.inv_one_plus_cos) * t.u_plus_w;
}

// cos and sin of a per-step spin angle by their Taylor series: exact to round-off for |angle| <= 0.1 rad,
// far beyond what one stable step turns an element (omega dt ~ 1e-6), and free of branches and libm
// calls, so the bond loop vectorises.
struct SpinCosSin {
  double c, s;
};
inline SpinCosSin spin_cos_sin(double angle) {
  const double a2 = angle * angle;
  const double c = 1.0 - 0.5 * a2 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0 * (1.0 - a2 / 90.0))));
  const double s = angle * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0))));
  return {c, s};
}

// Spin of v (normal to the unit axis n) about n, then removal of the round-off drift out of the plane.
inline Vec3 spin_in_plane(const Vec3& v, const Vec3& n, SpinCosSin cs) {
  const Vec3 r = cs.c * v + cs.s * n.cross(v);
  return r - n * n.dot(r);
}

// Elastic energy stored in the bond's springs (J).
inline double parallel_bond_energy(const ParallelBondParams& p, const ParallelBondState& s) {
  const BondSection sec = bond_section(p.radius);
  double e = 0.5 * s.fn * s.fn / (p.kn * sec.area);
  if (p.ks > 0) e += 0.5 * s.fs.squaredNorm() / (p.ks * sec.area);
  if (p.moment_factor > 0) {
    if (p.ks > 0) e += 0.5 * s.mt * s.mt / (p.moment_factor * p.ks * sec.polar);
    e += 0.5 * s.mb.squaredNorm() / (p.moment_factor * p.kn * sec.inertia);
  }
  return e;
}

// Always inlined: the bond loop then keeps the intermediates in registers instead of passing the
// output struct through memory.
[[gnu::always_inline]] inline ParallelBondOutput evaluate_parallel_bond(const ParallelBondParams& p, const ParallelBondState& s,
                                                 const ParallelBondInput& in) {
  // Reciprocals once, then products: divisions are the slowest instructions in the bond loop.
  const BondSection sec = bond_section(p.radius);
  const double length = in.branch.norm();
  const Vec3 n = in.branch * (1.0 / length);
  const Vec3 n_prev = in.branch_prev * (1.0 / in.branch_prev.norm());

  // Carry the stored shear force, bending moment and slip with the bond frame: tilt n_prev -> n,
  // then spin about n by the mean twist of the two elements.
  const Tilt tilt = tilt_between(n_prev, n);
  const SpinCosSin spin = spin_cos_sin(0.5 * (in.dtheta_i + in.dtheta_j).dot(n));
  ParallelBondOutput out;
  out.next = s;
  out.next.fs = spin_in_plane(tilt_in_plane(s.fs, tilt), n, spin);
  out.next.mb = spin_in_plane(tilt_in_plane(s.mb, tilt), n, spin);
  out.next.slip = spin_in_plane(tilt_in_plane(s.slip, tilt), n, spin);

  // Relative displacement of the contact point of j with respect to that of i; the lever arms use the
  // mid-step direction so a rigid rotation gives zero increment to third order in the angle.
  const double gap = length - in.radius_i - in.radius_j;
  const double arm_i = in.radius_i + 0.5 * gap;
  const double arm_j = in.radius_j + 0.5 * gap;
  const Vec3 mid = in.branch + in.branch_prev;
  const Vec3 n_mid = mid * (1.0 / mid.norm());
  const Vec3 du = (in.branch - in.branch_prev) + in.dtheta_j.cross(-arm_j * n_mid) -
                  in.dtheta_i.cross(arm_i * n_mid);
  const Vec3 du_shear = du - n * n.dot(du);

  const Vec3 dtheta = in.dtheta_j - in.dtheta_i;
  const double twist = dtheta.dot(n);
  const Vec3 bend = dtheta - twist * n;

  out.next.fn = bond_normal_force(p.kn, sec.area, length, s.rest_length);
  out.next.fs -= p.ks * sec.area * du_shear;
  out.next.slip += du_shear;
  out.next.mt -= p.moment_factor * p.ks * sec.polar * twist;
  out.next.mb -= p.moment_factor * p.kn * sec.inertia * bend;

  out.force_j = -out.next.fn * n + out.next.fs;
  const Vec3 moment_j = out.next.mt * n + out.next.mb;
  out.torque_j = (-arm_j * n).cross(out.force_j) + moment_j;
  out.torque_i = (arm_i * n).cross(-out.force_j) - moment_j;

  // Rim stresses: R/I = 4/(A R) and R/J = 2/(A R).
  const double beta = p.moment_contribution;
  const double inv_area = 1.0 / sec.area, inv_area_radius = 1.0 / (sec.area * p.radius);
  out.normal_stress = out.next.fn * inv_area;
  out.sigma = out.normal_stress + beta * out.next.mb.norm() * 4.0 * inv_area_radius;
  out.tau = out.next.fs.norm() * inv_area + beta * std::abs(out.next.mt) * 2.0 * inv_area_radius;
  return out;
}

}  // namespace demcp
