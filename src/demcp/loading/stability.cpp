// SPDX-License-Identifier: MIT
#include "demcp/loading/stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "demcp/backend/cpu.hpp"

namespace demcp {

namespace {

using Vector = Eigen::VectorXd;

// A·v = −M^-1/2 ∂f/∂q v by central differences of the engine's forces on a scratch copy.
class HessianProduct {
 public:
  HessianProduct(const System& s, double displacement) : reference_(s), work_(s) {
    reference_.model.damping.local = reference_.model.damping.viscous = 0.0;
    reference_.model.bond.rules.break_in_tension = reference_.model.bond.rules.break_in_shear = false;
    for (Vec3& v : reference_.elements.v) v.setZero();
    for (Vec3& w : reference_.elements.omega) w.setZero();
    if (!(reference_.dt > 0)) reference_.dt = 1.0;
    const Elements& e = s.elements;
    double radius_sum = 0;
    for (std::uint32_t el = 0; el < e.size(); ++el) {
      radius_sum += e.radius[el];
      if (e.motion[el] == Motion::free) free_.push_back(el);
    }
    length_ = displacement * radius_sum / static_cast<double>(std::max<std::size_t>(e.size(), 1));
    scale_.resize(6 * free_.size());
    for (std::size_t k = 0; k < free_.size(); ++k) {
      scale_.segment<3>(6 * k).setConstant(std::sqrt(e.inv_mass[free_[k]]));
      scale_.segment<3>(6 * k + 3).setConstant(std::sqrt(e.inv_inertia[free_[k]]));
    }
  }

  const std::vector<std::uint32_t>& free_elements() const { return free_; }
  const Vector& scale() const { return scale_; }
  Eigen::Index size() const { return scale_.size(); }

  void apply(const Vector& v, Vector& out) {
    // Step h so that the largest element displacement (or rotation × radius) is `length_`.
    double largest = 0;
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const double r = reference_.elements.radius[free_[k]];
      largest = std::max(largest, scale_(6 * k) * v.segment<3>(6 * k).norm());
      largest = std::max(largest, r * scale_(6 * k + 3) * v.segment<3>(6 * k + 3).norm());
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

 private:
  // Mass-weighted forces and moments M^-1/2 (f, t) at q = h v.
  void forces(const Vector& v, double h, Vector& out) {
    work_ = reference_;
    Elements& e = work_.elements;
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const std::uint32_t el = free_[k];
      e.x[el] += h * scale_(6 * k) * v.segment<3>(6 * k);
      e.omega[el] = h * scale_(6 * k + 3) * v.segment<3>(6 * k + 3) / work_.dt;  // rotation this "step"
    }
    cpu::evaluate_bonds(work_);
    cpu::evaluate_manybody(work_);
    if (work_.model.contact.enabled) cpu::evaluate_contacts(work_);
    cpu::gather_forces(work_);
    out.resize(size());
    for (std::size_t k = 0; k < free_.size(); ++k) {
      out.segment<3>(6 * k) = scale_(6 * k) * e.force[free_[k]];
      out.segment<3>(6 * k + 3) = scale_(6 * k + 3) * e.torque[free_[k]];
    }
  }

  System reference_, work_;
  std::vector<std::uint32_t> free_;
  Vector scale_, plus_;
  double length_ = 0;
};

// Orthonormal zero-energy modes in mass-weighted coordinates, present only when nothing is held:
// the 3 translations (and, for an open body, the 3 rigid rotations).
std::vector<Vector> rigid_modes(const System& s, const HessianProduct& A) {
  const auto& free = A.free_elements();
  std::vector<Vector> modes;
  if (free.size() != s.elements.size() || free.empty()) return modes;
  const Vector& scale = A.scale();
  for (int axis = 0; axis < 3; ++axis) {
    Vector t = Vector::Zero(A.size());
    for (std::size_t k = 0; k < free.size(); ++k) t(6 * k + axis) = 1.0 / scale(6 * k);
    modes.push_back(t);
  }
  if (!s.cell.periodic) {
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : s.elements.x) centre += p;
    centre /= static_cast<double>(s.elements.size());
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 theta = Vec3::Unit(axis);
      Vector r = Vector::Zero(A.size());
      for (std::size_t k = 0; k < free.size(); ++k) {
        r.segment<3>(6 * k) = theta.cross(s.elements.x[free[k]] - centre) / scale(6 * k);
        r.segment<3>(6 * k + 3) = theta / scale(6 * k + 3);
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

void project_out(const std::vector<Vector>& basis, Vector& w) {
  for (const Vector& q : basis) w -= q.dot(w) * q;
}

}  // namespace

StabilityReport check_stability(const System& s, const StabilitySettings& settings) {
  HessianProduct A(s, settings.displacement);
  const std::vector<Vector> rigid = rigid_modes(s, A);
  StabilityReport report{};
  report.dofs = static_cast<std::size_t>(A.size()) - rigid.size();
  if (report.dofs == 0) {
    report.stable = true;
    return report;
  }
  const int m_max = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(settings.iterations), report.dofs));
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> gauss;
  Vector q(A.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = gauss(rng);
  project_out(rigid, q);
  q.normalize();
  std::vector<Vector> Q;
  std::vector<double> alpha, beta;
  Vector w;
  for (int k = 0; k < m_max; ++k) {
    Q.push_back(q);
    A.apply(q, w);
    alpha.push_back(q.dot(w));
    // Full reorthogonalisation, twice ("twice is enough"): once is not, where β gets small (the null
    // space of unstiffened rotations), and the Ritz values then leave the spectrum.
    for (int pass = 0; pass < 2; ++pass) {
      project_out(Q, w);
      project_out(rigid, w);
    }
    const double b = w.norm();
    const double scale = std::abs(alpha.front()) + std::abs(alpha.back()) + 1e-300;
    if (k + 1 == m_max || b < 1e-12 * scale) {
      beta.push_back(b);
      break;
    }
    beta.push_back(b);
    q = w / b;
  }
  const auto m = static_cast<Eigen::Index>(alpha.size());
  const Vector diag = Eigen::Map<const Vector>(alpha.data(), m);
  const Vector sub = Eigen::Map<const Vector>(beta.data(), m).head(m - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> T;
  T.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
  report.iterations = static_cast<int>(m);
  report.lambda_min = T.eigenvalues()(0);
  report.lambda_max = T.eigenvalues()(m - 1);
  report.residual_min = std::abs(beta.back() * T.eigenvectors()(m - 1, 0));
  report.stable = report.lambda_min >= -settings.tolerance * std::abs(report.lambda_max);
  return report;
}

}  // namespace demcp
