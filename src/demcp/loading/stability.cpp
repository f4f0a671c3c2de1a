// SPDX-License-Identifier: MIT
#include "demcp/loading/stability.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "demcp/loading/linear_response.hpp"

namespace demcp {

namespace {

// The mass-weighted Hessian's scaling S = M^-1/2.
DofVector mass_scale(const System& s) {
  const std::vector<std::uint32_t> free = free_elements(s);
  DofVector scale(6 * free.size());
  for (std::size_t k = 0; k < free.size(); ++k) {
    scale.segment<3>(6 * k).setConstant(std::sqrt(s.elements.inv_mass[free[k]]));
    scale.segment<3>(6 * k + 3).setConstant(std::sqrt(s.elements.inv_inertia[free[k]]));
  }
  return scale;
}

}  // namespace

StabilityReport check_stability(const System& s, const StabilitySettings& settings) {
  HessianProduct A(s, mass_scale(s), settings.displacement);
  const std::vector<DofVector> rigid = rigid_modes(s, A);
  StabilityReport report{};
  report.dofs = static_cast<std::size_t>(A.size()) - rigid.size();
  if (report.dofs == 0) {
    report.stable = true;
    return report;
  }
  const int m_max = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(settings.iterations), report.dofs));
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> gauss;
  DofVector q(A.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q(i) = gauss(rng);
  project_out(rigid, q);
  q.normalize();
  std::vector<DofVector> Q;
  std::vector<double> alpha, beta;
  DofVector w;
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
  const DofVector diag = Eigen::Map<const DofVector>(alpha.data(), m);
  const DofVector sub = Eigen::Map<const DofVector>(beta.data(), m).head(m - 1);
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
