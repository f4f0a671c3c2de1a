// SPDX-License-Identifier: MIT
// The linear parallel bond (Potyondy & Cundall 2004; MODEL.md §3, PAPER_NOTES.md §1.2):
// normal, shear, twist and bend springs between two spheres, with rim stresses for failure.
// Normal force uses the total form F_n = k̄n A (l - l_rest) (exact, no drift); shear force and the
// moments are incremental, with the stored vectors carried along with the rotating bond frame.
// Sign conventions: n points from i to j; tension positive; forces and moments are those on j.
#pragma once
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
  double sigma, tau;  // rim stresses (Pa)
};

// Rotation matrix taking unit vector u to unit vector w (Rodrigues, no trigonometry).
inline Mat3 rotation_between(const Vec3& u, const Vec3& w) {
  const Vec3 k = u.cross(w);
  const double c = u.dot(w);
  if (c <= -1.0 + 1e-12) return -Mat3::Identity();  // antiparallel: not reachable within one step
  Mat3 r = (k / (1.0 + c)) * k.transpose();
  r.diagonal().array() += c;
  r(0, 1) -= k.z(); r(1, 0) += k.z();
  r(0, 2) += k.y(); r(2, 0) -= k.y();
  r(1, 2) -= k.x(); r(2, 1) += k.x();
  return r;
}

// Rotation matrix by angle about a unit axis. Per-step spins are tiny (ω dt ~ 1e-6), where the Taylor
// series is exact to round-off and much cheaper than sin and cos.
inline Mat3 rotation_about(const Vec3& axis, double angle) {
  double c, s;
  const double a2 = angle * angle;
  if (a2 < 1e-6) {
    c = 1.0 - 0.5 * a2 * (1.0 - a2 / 12.0);
    s = angle * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0));
  } else {
    c = std::cos(angle);
    s = std::sin(angle);
  }
  Mat3 r = ((1.0 - c) * axis) * axis.transpose();
  r.diagonal().array() += c;
  const Vec3 a = s * axis;
  r(0, 1) -= a.z(); r(1, 0) += a.z();
  r(0, 2) += a.y(); r(2, 0) -= a.y();
  r(1, 2) -= a.x(); r(2, 1) += a.x();
  return r;
}

inline Vec3 rotate_about(const Vec3& axis, double angle, const Vec3& v) { return rotation_about(axis, angle) * v; }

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

inline ParallelBondOutput evaluate_parallel_bond(const ParallelBondParams& p, const ParallelBondState& s,
                                                 const ParallelBondInput& in) {
  const BondSection sec = bond_section(p.radius);
  const double length = in.branch.norm();
  const Vec3 n = in.branch / length;
  const Vec3 n_prev = in.branch_prev.normalized();

  // Carry the stored shear force, bending moment and slip with the bond frame: tilt n_prev -> n,
  // then spin about n by the mean twist of the two elements.
  const double spin = 0.5 * (in.dtheta_i + in.dtheta_j).dot(n);
  const Mat3 frame_rotation = rotation_about(n, spin) * rotation_between(n_prev, n);
  auto carry = [&](const Vec3& v) {
    const Vec3 r = frame_rotation * v;
    return Vec3(r - n * n.dot(r));  // remove round-off drift out of the contact plane
  };
  ParallelBondOutput out;
  out.next = s;
  out.next.fs = carry(s.fs);
  out.next.mb = carry(s.mb);
  out.next.slip = carry(s.slip);

  // Relative displacement of the contact point of j with respect to that of i; the lever arms use the
  // mid-step direction so a rigid rotation gives zero increment to third order in the angle.
  const double gap = length - in.radius_i - in.radius_j;
  const double arm_i = in.radius_i + 0.5 * gap;
  const double arm_j = in.radius_j + 0.5 * gap;
  const Vec3 n_mid = (in.branch + in.branch_prev).normalized();
  const Vec3 du = (in.branch - in.branch_prev) + in.dtheta_j.cross(-arm_j * n_mid) -
                  in.dtheta_i.cross(arm_i * n_mid);
  const Vec3 du_shear = du - n * n.dot(du);

  const Vec3 dtheta = in.dtheta_j - in.dtheta_i;
  const double twist = dtheta.dot(n);
  const Vec3 bend = dtheta - twist * n;

  out.next.fn = p.kn * sec.area * (length - s.rest_length);
  out.next.fs -= p.ks * sec.area * du_shear;
  out.next.slip += du_shear;
  out.next.mt -= p.moment_factor * p.ks * sec.polar * twist;
  out.next.mb -= p.moment_factor * p.kn * sec.inertia * bend;

  out.force_j = -out.next.fn * n + out.next.fs;
  const Vec3 moment_j = out.next.mt * n + out.next.mb;
  out.torque_j = (-arm_j * n).cross(out.force_j) + moment_j;
  out.torque_i = (arm_i * n).cross(-out.force_j) - moment_j;

  const double beta = p.moment_contribution;
  out.sigma = out.next.fn / sec.area + beta * out.next.mb.norm() * p.radius / sec.inertia;
  out.tau = out.next.fs.norm() / sec.area + beta * std::abs(out.next.mt) * p.radius / sec.polar;
  return out;
}

}  // namespace demcp
