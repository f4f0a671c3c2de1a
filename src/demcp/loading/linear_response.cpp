// SPDX-License-Identifier: MIT
#include "demcp/loading/linear_response.hpp"

#include <algorithm>
#include <cmath>

#include "demcp/backend/backend.hpp"
#include "demcp/bonds/bond_end.hpp"
#include "demcp/dynamics/step.hpp"

namespace demcp {

std::vector<std::uint32_t> free_elements(const System& s) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t el = 0; el < s.elements.size(); ++el)
    if (s.elements.motion[el] == Motion::free) out.push_back(el);
  return out;
}

ElementStiffness element_stiffness(const System& s) {
  const Elements& e = s.elements;
  const Bonds& B = s.bonds;
  const double mf = s.model.bond.moment_factor;
  ElementStiffness k{std::vector<double>(e.size(), 0.0), std::vector<double>(e.size(), 0.0)};
  for_each_bond_end(s, false, [&](const BondEnd& end) {
    const std::uint32_t b = end.bond, el = end.element;
    const BondSection& sec = end.section;
    const double kn = B.kn[b] * sec.area, ks = B.ks[b] * sec.area;
    k.translation[el] += std::max(kn, ks);
    k.rotation[el] += ks * end.arm * end.arm + mf * std::max(B.kn[b] * sec.inertia, B.ks[b] * sec.polar);
  });
  backend::add_manybody_stiffness(s, k.translation);
  return k;
}

HessianProduct::HessianProduct(const System& s, DofVector scale, double displacement)
    : reference_(s), free_(free_elements(s)), scale_(std::move(scale)) {
  reference_.model.damping.local = reference_.model.damping.viscous = 0.0;
  reference_.model.bond.rules.break_in_tension = reference_.model.bond.rules.break_in_shear = false;
  for (Vec3& v : reference_.elements.v) v.setZero();
  for (Vec3& w : reference_.elements.omega) w.setZero();
  if (!(reference_.dt > 0)) reference_.dt = 1.0;
  work_ = reference_;
  double radius_sum = 0;
  for (double r : s.elements.radius) radius_sum += r;
  length_ = displacement * radius_sum / static_cast<double>(std::max<std::size_t>(s.elements.size(), 1));
}

void HessianProduct::apply(const DofVector& v, DofVector& out) {
  // Step h so that the largest element displacement (or rotation × radius) is `length_`.
  double largest = 0;
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const double r = reference_.elements.radius[free_[k]];
    largest = std::max(largest, (scale_.segment<3>(6 * k).cwiseProduct(v.segment<3>(6 * k))).norm());
    largest = std::max(largest, r * (scale_.segment<3>(6 * k + 3).cwiseProduct(v.segment<3>(6 * k + 3))).norm());
  }
  if (largest == 0) {
    out.setZero(v.size());
    return;
  }
  const double h = length_ / largest;
  forces(v, h, plus_);
  forces(v, -h, out);
  out = -(plus_ - out) / (2 * h);
}

const System& HessianProduct::displaced(const DofVector& v, double h) {
  // Each product starts from the same state: restore what an evaluation reads and changes, the
  // positions and the bonds' incremental history (its outputs are overwritten); copying the whole
  // system would cost as much as the evaluation.
  Elements& e = work_.elements;
  Bonds& B = work_.bonds;
  const Bonds& B0 = reference_.bonds;
  e.x = reference_.elements.x;
  B.fs = B0.fs;
  B.mt = B0.mt;
  B.mb = B0.mb;
  B.slip = B0.slip;
  B.branch_prev = B0.branch_prev;
  if (work_.model.contact.enabled) work_.contacts = reference_.contacts;  // its list follows the motion
  for (std::size_t k = 0; k < free_.size(); ++k) {
    const std::uint32_t el = free_[k];
    e.x[el] += h * scale_.segment<3>(6 * k).cwiseProduct(v.segment<3>(6 * k));
    e.omega[el] = h * scale_.segment<3>(6 * k + 3).cwiseProduct(v.segment<3>(6 * k + 3)) / work_.dt;  // rotation this "step"
  }
  accumulate_forces(work_);
  return work_;
}

void HessianProduct::forces(const DofVector& v, double h, DofVector& out) { scaled_forces(displaced(v, h), *this, out); }

std::vector<DofVector> rigid_modes(const System& s, const HessianProduct& A) {
  const auto& free = A.free();
  std::vector<DofVector> modes;
  if (free.size() != s.elements.size() || free.empty()) return modes;
  const DofVector& scale = A.scale();
  // q = S y, so a rigid motion q is y = S^-1 q (a component with S = 0 is not an unknown).
  const auto unscale = [&](Eigen::Index i, double q) { return scale(i) > 0 ? q / scale(i) : 0.0; };
  for (int axis = 0; axis < 3; ++axis) {
    DofVector t = DofVector::Zero(A.size());
    for (std::size_t k = 0; k < free.size(); ++k) t(6 * k + axis) = unscale(6 * k + axis, 1.0);
    modes.push_back(t);
  }
  if (!s.cell.periodic) {
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : s.elements.x) centre += p;
    centre /= static_cast<double>(s.elements.size());
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 theta = Vec3::Unit(axis);
      DofVector r = DofVector::Zero(A.size());
      for (std::size_t k = 0; k < free.size(); ++k) {
        const Vec3 u = theta.cross(s.elements.x[free[k]] - centre);
        for (int c = 0; c < 3; ++c) {
          r(6 * k + c) = unscale(6 * k + c, u(c));
          r(6 * k + 3 + c) = unscale(6 * k + 3 + c, theta(c));
        }
      }
      modes.push_back(r);
    }
  }
  for (std::size_t i = 0; i < modes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) modes[i] -= modes[j].dot(modes[i]) * modes[j];
    modes[i].normalize();
  }
  return modes;
}

void project_out(const std::vector<DofVector>& basis, DofVector& w) {
  for (const DofVector& q : basis) w -= q.dot(w) * q;
}

double residual_ratio(const DofVector& r, const HessianProduct& A, double bond_force) {
  const std::vector<std::uint32_t>& free = A.free();
  if (free.empty() || !(bond_force > 0)) return 0.0;
  const auto unscaled = [&](Eigen::Index first) {
    Vec3 v;
    for (int c = 0; c < 3; ++c) {
      const double sc = A.scale()(first + c);
      v(c) = sc > 0 ? r(first + c) / sc : 0.0;
    }
    return v;
  };
  double sum = 0;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const auto at = static_cast<Eigen::Index>(6 * k);
    sum += unbalanced_magnitude(unscaled(at), unscaled(at + 3), A.reference().elements.radius[free[k]]);
  }
  return sum / static_cast<double>(free.size()) / bond_force;
}

void scaled_forces(const System& s, const HessianProduct& A, DofVector& out) {
  const std::vector<std::uint32_t>& free = A.free();
  const DofVector& scale = A.scale();
  out.resize(A.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    out.segment<3>(6 * k) = scale.segment<3>(6 * k).cwiseProduct(s.elements.force[free[k]]);
    out.segment<3>(6 * k + 3) = scale.segment<3>(6 * k + 3).cwiseProduct(s.elements.torque[free[k]]);
  }
}

DofVector jacobi_scale(const System& s) {
  const std::vector<std::uint32_t> free = free_elements(s);
  const ElementStiffness K = element_stiffness(s);
  DofVector scale(6 * free.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    const double kt = K.translation[free[k]], kr = K.rotation[free[k]];
    scale.segment<3>(6 * k).setConstant(kt > 0 ? 1.0 / std::sqrt(kt) : 0.0);
    scale.segment<3>(6 * k + 3).setConstant(kr > 0 ? 1.0 / std::sqrt(kr) : 0.0);
  }
  return scale;
}

ConjugateGradientResult conjugate_gradient(HessianProduct& A, const std::vector<DofVector>& rigid, DofVector& r,
                                           DofVector& y, double bond_force, double tolerance, int max_iterations) {
  ConjugateGradientResult result;
  y.setZero(A.size());
  DofVector p = r, Ap;
  double rr = r.dot(r);
  while (result.iterations < max_iterations && residual_ratio(r, A, bond_force) > tolerance) {
    A.apply(p, Ap);
    project_out(rigid, Ap);
    ++result.iterations;
    // Curvature along p, relative to the preconditioned diagonal (order one): below 1e-9 p is a
    // mechanism (e.g. shear of a simple cubic lattice without shear springs), whose force no
    // linear solve balances, and the finite differences are noise there.
    // Clearly negative curvature is an unstable mode, not a mechanism.
    const double pAp = p.dot(Ap);
    if (!(pAp > 1e-9 * p.squaredNorm())) {
      result.negative_curvature = pAp < -1e-9 * p.squaredNorm();
      break;
    }
    const double alpha = rr / pAp;
    y += alpha * p;
    r -= alpha * Ap;
    const double rr_next = r.dot(r);
    p = r + (rr_next / rr) * p;
    rr = rr_next;
  }
  return result;
}

StaticResult solve_static(System& s, const StaticSettings& settings) {
  for (Vec3& v : s.elements.v) v.setZero();
  for (Vec3& w : s.elements.omega) w.setZero();
  if (!(s.dt > 0)) s.dt = 1.0;
  evaluate_forces(s, true);
  const std::vector<std::uint32_t> free = free_elements(s);
  const DofVector scale = jacobi_scale(s);
  StaticResult result{0, s.measures.unbalanced_ratio(), false};
  constexpr int max_passes = 8;
  DofVector y;
  for (int pass = 0; pass < max_passes && result.residual > settings.tolerance &&
                     result.iterations < settings.max_iterations;
       ++pass) {
    HessianProduct A(s, scale, settings.displacement);
    const std::vector<DofVector> rigid = rigid_modes(s, A);
    DofVector r;
    scaled_forces(s, A, r);
    project_out(rigid, r);
    const ConjugateGradientResult cg = conjugate_gradient(A, rigid, r, y, s.measures.mean_bond_force,
                                                          settings.tolerance, settings.max_iterations - result.iterations);
    result.iterations += cg.iterations;
    result.negative_curvature = result.negative_curvature || cg.negative_curvature;
    const System before = s;
    // Apply u = S y as one increment, as a time step would (rotation through ω dt); then evaluate
    // again at rest so the torques carry no damping of that rotation.
    for (std::size_t k = 0; k < free.size(); ++k) {
      const std::uint32_t el = free[k];
      s.elements.x[el] += scale.segment<3>(6 * k).cwiseProduct(y.segment<3>(6 * k));
      s.elements.omega[el] = scale.segment<3>(6 * k + 3).cwiseProduct(y.segment<3>(6 * k + 3)) / s.dt;
    }
    evaluate_forces(s, false);
    for (Vec3& w : s.elements.omega) w.setZero();
    evaluate_forces(s, true);
    const double residual = s.measures.unbalanced_ratio();
    if (!(residual < result.residual)) {  // what is left (a mechanism's force, noise) no linear solve removes
      s = before;
      break;
    }
    const bool slow = !(residual < 0.5 * result.residual);
    result.residual = residual;
    if (slow) break;
  }
  return result;
}

}  // namespace demcp
