// SPDX-License-Identifier: MIT
// The linear parallel bond (Potyondy & Cundall 2004; docs/model.md §3):
// normal, shear, twist and bend springs between two spheres, with rim stresses for failure.
// Normal force uses the total form F_n = k̄n A (l - l_rest) (exact, no drift); shear force and the
// moments are incremental, with the stored vectors carried along with the rotating bond frame.
// Sign conventions: n points from i to j; tension positive; forces and moments are those on j.
#pragma once
#include <algorithm>
#include <cmath>

#include "demcp/core/lanes.hpp"
#include "demcp/core/math.hpp"

namespace demcp {

// Every law below is a template over the number type T: double for one bond, Lanes for one bond per
// SIMD lane in the back-end's loop (core/lanes.hpp). The double instances carry the familiar names.
// The pieces of the bond law are always inlined, so the bond loop keeps its intermediates in registers.
template <class T> struct BondSectionT {
  T area, inertia, polar;  // A = πR̄², I = πR̄⁴/4, J = πR̄⁴/2
};
using BondSection = BondSectionT<double>;

template <class T> [[gnu::always_inline]] inline BondSectionT<T> bond_section(const T& radius) {
  const T r2 = radius * radius;
  const T area = M_PI * r2;
  return {area, 0.25 * area * r2, 0.5 * area * r2};
}

// Bond radius R̄ = λ̄ min(Ri, Rj) (docs/model.md §3).
template <class T> [[gnu::always_inline]] inline T bond_radius(double multiplier, const T& radius_i, const T& radius_j) {
  using std::min;
  return multiplier * min(radius_i, radius_j);
}

// Total-form normal force, tension positive: k̄n A (l - l_rest).
template <class T> [[gnu::always_inline]] inline T bond_normal_force(const T& kn, const T& area, const T& length, const T& rest_length) {
  return kn * area * (length - rest_length);
}

// The torque on j from the torque on i: the bond's forces and moments are balanced, and the lever
// arms of the two ends add up to the branch, so torque_i + torque_j + branch x force_j = 0.
inline Vec3 torque_on_j(const Vec3& torque_i, const Vec3& branch, const Vec3& force_j) {
  return -torque_i - branch.cross(force_j);
}

template <class T> struct ParallelBondParamsT {
  T kn, ks;                    // per-area stiffness (Pa/m)
  T radius;                    // bond radius (m)
  double moment_factor;        // multiplier on the bend and twist stiffness (1 = PFC)
  double moment_contribution;  // β̄ in the rim stresses
};

template <class T> struct ParallelBondStateT {
  T rest_length;
  T fn;
  Vec3T<T> fs;
  T mt;
  Vec3T<T> mb;
  Vec3T<T> slip;
};

template <class T> struct ParallelBondInputT {
  Vec3T<T> branch;              // x_j - x_i now
  Vec3T<T> branch_prev;         // x_j - x_i at the last evaluation
  Vec3T<T> dtheta_i, dtheta_j;  // rotation increments of i and j since the last evaluation (rad)
  T radius_i, radius_j;
};

template <class T> struct ParallelBondOutputT {
  ParallelBondStateT<T> next;
  Vec3T<T> force_j;
  Vec3T<T> torque_i, torque_j;
  T sigma, tau;     // rim stresses (Pa)
  T normal_stress;  // F_n / A (Pa), for the friction term of the shear limit
};

using ParallelBondParams = ParallelBondParamsT<double>;
using ParallelBondState = ParallelBondStateT<double>;
using ParallelBondInput = ParallelBondInputT<double>;
using ParallelBondOutput = ParallelBondOutputT<double>;

// Carrying the stored in-plane vectors (shear force, bending moment, slip) with the bond frame.
// They lie in the plane normal to the previous direction u; tilting it onto the new direction w is
// the Rodrigues rotation u -> w, which for such v reduces to v - (w.v)/(1 + u.w) (u + w). One tilt
// serves the three vectors of a bond. The guard keeps an antiparallel flip (impossible within one
// step) finite instead of dividing by zero.
template <class T> struct TiltT {
  Vec3T<T> w, u_plus_w;
  T inv_one_plus_cos;
};
template <class T> [[gnu::always_inline]] inline TiltT<T> tilt_between(const Vec3T<T>& u, const Vec3T<T>& w) {
  using std::max;
  return {w, u + w, 1.0 / max(T(1.0) + dot(u, w), T(1e-12))};
}
template <class T> [[gnu::always_inline]] inline Vec3T<T> tilt_in_plane(const Vec3T<T>& v, const TiltT<T>& t) {
  return v - (dot(t.w, v) * t.inv_one_plus_cos) * t.u_plus_w;
}

// cos and sin of a per-step spin angle by their Taylor series: exact to round-off for |angle| <= 0.1 rad,
// far beyond what one stable step turns an element (omega dt ~ 1e-6), and free of branches and libm
// calls, so the bond loop vectorises.
template <class T> struct SpinCosSinT {
  T c, s;
};
template <class T> [[gnu::always_inline]] inline SpinCosSinT<T> spin_cos_sin(const T& angle) {
  const T a2 = angle * angle;
  const T c = 1.0 - 0.5 * a2 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0 * (1.0 - a2 / 90.0))));
  const T s = angle * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0))));
  return {c, s};
}

// Spin of v (normal to the unit axis n) about n, then removal of the round-off drift out of the plane.
template <class T> [[gnu::always_inline]] inline Vec3T<T> spin_in_plane(const Vec3T<T>& v, const Vec3T<T>& n, const SpinCosSinT<T>& cs) {
  const Vec3T<T> r = cs.c * v + cs.s * cross(n, v);
  return r - n * dot(n, r);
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
template <class T>
[[gnu::always_inline]] inline ParallelBondOutputT<T> evaluate_parallel_bond(const ParallelBondParamsT<T>& p,
                                                                            const ParallelBondStateT<T>& s,
                                                                            const ParallelBondInputT<T>& in) {
  using V = Vec3T<T>;
  using std::abs;
  // Reciprocals once, then products: divisions are the slowest instructions in the bond loop.
  const BondSectionT<T> sec = bond_section(p.radius);
  const T length = norm(in.branch);
  const V n = in.branch * (1.0 / length);
  const V n_prev = in.branch_prev * (1.0 / norm(in.branch_prev));

  // Carry the stored shear force, bending moment and slip with the bond frame: tilt n_prev -> n,
  // then spin about n by the mean twist of the two elements.
  const TiltT<T> tilt = tilt_between<T>(n_prev, n);
  const SpinCosSinT<T> spin = spin_cos_sin<T>(0.5 * dot(in.dtheta_i + in.dtheta_j, n));
  ParallelBondOutputT<T> out;
  out.next = s;
  out.next.fs = spin_in_plane<T>(tilt_in_plane<T>(s.fs, tilt), n, spin);
  out.next.mb = spin_in_plane<T>(tilt_in_plane<T>(s.mb, tilt), n, spin);
  out.next.slip = spin_in_plane<T>(tilt_in_plane<T>(s.slip, tilt), n, spin);

  // Relative displacement of the contact point of j with respect to that of i; the lever arms use the
  // mid-step direction so a rigid rotation gives zero increment to third order in the angle.
  const T gap = length - in.radius_i - in.radius_j;
  const T arm_i = in.radius_i + 0.5 * gap;
  const T arm_j = in.radius_j + 0.5 * gap;
  const V mid = in.branch + in.branch_prev;
  const V n_mid = mid * (1.0 / norm(mid));
  const V du = (in.branch - in.branch_prev) + cross(in.dtheta_j, -arm_j * n_mid) - cross(in.dtheta_i, arm_i * n_mid);
  const V du_shear = du - n * dot(n, du);

  const V dtheta = in.dtheta_j - in.dtheta_i;
  const T twist = dot(dtheta, n);
  const V bend = dtheta - twist * n;

  out.next.fn = bond_normal_force<T>(p.kn, sec.area, length, s.rest_length);
  out.next.fs -= p.ks * sec.area * du_shear;
  out.next.slip += du_shear;
  out.next.mt -= p.moment_factor * p.ks * sec.polar * twist;
  out.next.mb -= p.moment_factor * p.kn * sec.inertia * bend;

  out.force_j = -out.next.fn * n + out.next.fs;
  const V moment_j = out.next.mt * n + out.next.mb;
  out.torque_j = cross(-arm_j * n, out.force_j) + moment_j;
  out.torque_i = cross(arm_i * n, -out.force_j) - moment_j;

  // Rim stresses: R/I = 4/(A R) and R/J = 2/(A R).
  const double beta = p.moment_contribution;
  const T inv_area = 1.0 / sec.area, inv_area_radius = 1.0 / (sec.area * p.radius);
  out.normal_stress = out.next.fn * inv_area;
  out.sigma = out.normal_stress + beta * norm(out.next.mb) * 4.0 * inv_area_radius;
  out.tau = norm(out.next.fs) * inv_area + beta * abs(out.next.mt) * 2.0 * inv_area_radius;
  return out;
}

}  // namespace demcp
