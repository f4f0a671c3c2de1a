// SPDX-License-Identifier: MIT
#include "demcp/loading/elastic_probe.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "demcp/backend/cpu.hpp"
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
    sigma -= (B.force_j[b] + cpu::manybody_pair_force(s, b)) * B.branch_prev[b].transpose();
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
  // The 12 strained states are independent: small cells solve them in parallel, one per thread
  // (each on its own copy, so the bits do not depend on the thread count); large cells solve them in
  // turn with every stage parallel inside.
  struct State {
    Vec6 affine, relaxed;
    int iterations;
    double residual;
    bool negative_curvature;
  };
  std::array<State, 12> states;
  const bool parallel_states = reference.elements.size() <= 4096;
  const StaticSettings solver{.tolerance = settings.relax_tolerance, .max_iterations = settings.max_iterations};
#pragma omp parallel for schedule(dynamic) if (parallel_states)
  for (int k = 0; k < 12; ++k) {
    const int J = k / 2;
    const double h = k % 2 == 0 ? settings.strain : -settings.strain;
    System s = reference;
    s.model.bond.rules.break_in_tension = s.model.bond.rules.break_in_shear = false;
    s.model.bond.rewiring = false;  // the elastic response of the assembled network: no new bonds either
    for (Vec3& w : s.elements.omega) w.setZero();
    for (Vec3& v : s.elements.v) v.setZero();
    const Mat3 F = Mat3::Identity() + voigt_strain(J, h);
    for (Vec3& p : s.elements.x) p = F * p;
    s.cell.H = F * s.cell.H;
    evaluate_forces(s, true);
    states[k].affine = voigt_stress(love_weber_stress(s));
    const StaticResult relaxed = solve_static(s, solver);
    states[k].iterations = relaxed.iterations;
    states[k].residual = relaxed.residual;
    states[k].negative_curvature = relaxed.negative_curvature;
    states[k].relaxed = voigt_stress(love_weber_stress(s));
  }
  StiffnessMeasurement out;
  out.max_iterations_used = 0;
  out.worst_residual = 0;
  out.negative_curvature = false;
  Mat6 C, C0;
  for (int J = 0; J < 6; ++J) {
    const State &plus = states[2 * J], &minus = states[2 * J + 1];
    C.col(J) = (plus.relaxed - minus.relaxed) / (2.0 * settings.strain);
    C0.col(J) = (plus.affine - minus.affine) / (2.0 * settings.strain);
    for (const State* st : {&plus, &minus}) {
      out.max_iterations_used = std::max(out.max_iterations_used, st->iterations);
      out.worst_residual = std::max(out.worst_residual, st->residual);
      out.negative_curvature = out.negative_curvature || st->negative_curvature;
    }
  }
  out.asymmetry = (C - C.transpose()).norm() / C.norm();
  out.C = 0.5 * (C + C.transpose());
  out.C_unrelaxed = 0.5 * (C0 + C0.transpose());
  return out;
}

}  // namespace demcp
