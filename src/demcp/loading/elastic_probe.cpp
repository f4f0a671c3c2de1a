// SPDX-License-Identifier: MIT
#include "demcp/loading/elastic_probe.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "demcp/backend/backend.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/linear_response.hpp"

namespace demcp {

Mat3 love_weber_stress(const System& s) {
  Mat3 sigma = Mat3::Zero();
  const Bonds& B = s.bonds;
  for (std::uint32_t b = 0; b < B.size(); ++b) {
    if (B.state[b] != BondState::intact) continue;
    // Force on i by j is -(bond force + many-body pair force); branch l = x_j - x_i (its value at the
    // last evaluation).
    sigma -= (B.force_j[b] + backend::manybody_pair_force(s, b)) * B.branch_prev[b].transpose();
  }
  sigma /= s.cell.volume();
  return 0.5 * (sigma + sigma.transpose());
}

Mat3 voigt_strain(int component, double h) {
  Mat3 e = Mat3::Zero();
  static constexpr int pairs[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  const int a = pairs[component][0], b = pairs[component][1];
  if (a == b) {
    e(a, a) = h;
  } else {
    e(a, b) = e(b, a) = 0.5 * h;  // engineering shear γ = 2ε
  }
  return e;
}

namespace {
Vec6 voigt_stress(const Mat3& s) { return (Vec6() << s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1)).finished(); }
}  // namespace

void scale_inertia_to_timestep(System& s, double dt, double safety) {
  // m_i >= 2 K_i (dt/safety)^2 / 2 with the element stiffness sums of the critical step.
  const ElementStiffness K = element_stiffness(s);
  const std::vector<double>&k_tr = K.translation, &k_rot = K.rotation;
  const Elements& e = s.elements;
  const double step = dt / safety;
  for (std::size_t el = 0; el < e.size(); ++el) {
    // Δt_c = √2 √(m/K) >= step  <=>  m >= K step² / 2
    const double m_min = 0.5 * k_tr[el] * step * step, i_min = 0.5 * k_rot[el] * step * step;
    s.elements.inv_mass[el] = std::min(s.elements.inv_mass[el], m_min > 0 ? 1.0 / m_min : s.elements.inv_mass[el]);
    s.elements.inv_inertia[el] =
        std::min(s.elements.inv_inertia[el], i_min > 0 ? 1.0 / i_min : s.elements.inv_inertia[el]);
  }
}

StiffnessMeasurement measure_stiffness(const System& reference, const ProbeSettings& settings) {
  // Everything is linearised about the reference, each part by a central difference (exact to O(h²)):
  //   affine:     σ_a(±h) of the cell strained by ±h (elements moved with it);
  //   relaxation: H u = g, g = (f(+h) − f(−h))/2 the force the strain h puts on the elements, H the
  //               reference's Hessian (conjugate gradient, linear_response.hpp);
  //   relaxed:    C_J = (σ_a(+h) − σ_a(−h) + σ(+u) − σ(−u)) / 2h, σ(±u) of the reference displaced by ±u.
  // This is the central difference of the relaxed stresses at ±h (u(−h) = −u(+h) to first order) with
  // one solve per component instead of two. The six components are independent: small cells solve
  // them in parallel, one per thread (each on its own copies, so the bits do not depend on the thread
  // count); large cells solve them in turn with every stage parallel inside.
  struct Component {
    Vec6 affine, relaxed;
    int iterations;
    double residual;
    bool negative_curvature;
  };
  std::array<Component, 6> components;
  System rest = reference;
  rest.model.bond.rules.break_in_tension = rest.model.bond.rules.break_in_shear = false;
  rest.model.bond.rewiring = false;  // the elastic response of the assembled network: no new bonds either
  for (Vec3& w : rest.elements.omega) w.setZero();
  for (Vec3& v : rest.elements.v) v.setZero();
  const DofVector scale = jacobi_scale(rest);
  const double h = settings.strain;
  const bool parallel_components = reference.elements.size() <= 4096;
  backend::for_each_task(6, [&](int J) {
    const auto strained = [&](double strain) {
      System s = rest;
      const Mat3 F = Mat3::Identity() + voigt_strain(J, strain);
      for (Vec3& p : s.elements.x) p = F * p;
      s.cell.H = F * s.cell.H;
      evaluate_forces(s, true);
      return s;
    };
    Component& c = components[J];
    HessianProduct A(rest, scale, StaticSettings{}.displacement);
    const std::vector<DofVector> rigid = rigid_modes(rest, A);
    DofVector r, y;
    double bond_force = 0;
    {  // the strained copies are needed only for the affine stress and the right-hand side
      const System plus = strained(h), minus = strained(-h);
      c.affine = (voigt_stress(love_weber_stress(plus)) - voigt_stress(love_weber_stress(minus))) / (2 * h);
      DofVector f_minus;
      scaled_forces(plus, A, r);
      scaled_forces(minus, A, f_minus);
      r = 0.5 * (r - f_minus);
      project_out(rigid, r);
      bond_force = plus.measures.mean_bond_force;
    }
    const ConjugateGradientResult cg =
        conjugate_gradient(A, rigid, r, y, bond_force, settings.relax_tolerance, settings.max_iterations);
    c.iterations = cg.iterations;
    c.negative_curvature = cg.negative_curvature;
    c.residual = residual_ratio(r, A, bond_force);
    const Vec6 relaxation_plus = voigt_stress(love_weber_stress(A.displaced(y, 1.0)));
    const Vec6 relaxation_minus = voigt_stress(love_weber_stress(A.displaced(y, -1.0)));
    c.relaxed = c.affine + (relaxation_plus - relaxation_minus) / (2 * h);
  }, parallel_components);
  StiffnessMeasurement out;
  out.max_iterations_used = 0;
  out.worst_residual = 0;
  out.negative_curvature = false;
  Mat6 C, C0;
  for (int J = 0; J < 6; ++J) {
    const Component& c = components[J];
    C.col(J) = c.relaxed;
    C0.col(J) = c.affine;
    out.max_iterations_used = std::max(out.max_iterations_used, c.iterations);
    out.worst_residual = std::max(out.worst_residual, c.residual);
    out.negative_curvature = out.negative_curvature || c.negative_curvature;
  }
  out.asymmetry = (C - C.transpose()).norm() / C.norm();
  out.C = 0.5 * (C + C.transpose());
  out.C_unrelaxed = 0.5 * (C0 + C0.transpose());
  return out;
}

}  // namespace demcp
