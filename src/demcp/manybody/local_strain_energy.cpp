// SPDX-License-Identifier: MIT
#include "demcp/manybody/local_strain_energy.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

#include "demcp/analysis/local_strain.hpp"
#include "demcp/manybody/voigt.hpp"

namespace demcp {

ManyBodyPrecompute manybody_precompute(const Vec3* X, int count) {
  ManyBodyPrecompute pre;
  pre.valid = invert_reference_fabric(X, count, pre.V_inv);
  return pre;
}

double manybody_energy_forces(const Vec3* X, const Vec3* x, int count,
                              const ManyBodyPrecompute& pre, double omega, const Mat6& dC,
                              Vec3* f_neighbours) {
  if (!pre.valid) {
    for (int j = 0; j < count; ++j) f_neighbours[j].setZero();
    return 0.0;
  }
  // Displacement gradient H = F − I = Σ_j (x_j − X_j) X_jᵀ V⁻¹, and E = ½(H + Hᵀ + HᵀH): the same
  // F = W V⁻¹ as in local_strain, without the cancellation of FᵀF − I at small strain.
  Mat3 D = Mat3::Zero();
  for (int j = 0; j < count; ++j) D.noalias() += (x[j] - X[j]) * X[j].transpose();
  const Mat3 H = D * pre.V_inv;
  const Mat3 F = Mat3::Identity() + H;
  const Mat3 E = 0.5 * (H + H.transpose() + H.transpose() * H);
  const Vec6 e = strain_to_voigt(E);
  const Vec6 s = dC * e;
  // dE_i = Ω S:dE with dE = sym(Fᵀ dF) and dF = dx_j X_jᵀ V⁻¹, so ∂E_i/∂x_j = Ω F S V⁻¹ X_j.
  const Mat3 G = omega * F * stress_from_voigt(s) * pre.V_inv;
  for (int j = 0; j < count; ++j) f_neighbours[j].noalias() = -G * X[j];
  return 0.5 * omega * e.dot(s);
}

Mat3 manybody_deformation_gradient(const Vec3* X, const Vec3* x, int count, const ManyBodyPrecompute& pre) {
  if (!pre.valid) return Mat3::Identity();
  Mat3 D = Mat3::Zero();
  for (int j = 0; j < count; ++j) D.noalias() += (x[j] - X[j]) * X[j].transpose();
  return Mat3::Identity() + D * pre.V_inv;
}

Mat3 polar_rotation(const Mat3& F) {
  if (!(F.determinant() > 0)) return Mat3::Identity();
  // F = P Σ Qᵀ gives R = P Qᵀ, a proper rotation since det F > 0.
  const Eigen::JacobiSVD<Mat3> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

double strain_eigenvalue_bound(const Mat6& dC) {
  return Eigen::SelfAdjointEigenSolver<Mat6>(mandel_form(dC), Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().maxCoeff();
}

double manybody_stiffness_bound(const Vec3* X, int count, const ManyBodyPrecompute& pre, double omega,
                                double lambda, double* k_neighbours) {
  if (!pre.valid) {
    for (int j = 0; j < count; ++j) k_neighbours[j] = 0.0;
    return 0.0;
  }
  Vec3 g_self = Vec3::Zero();
  double sum = 0;
  for (int j = 0; j < count; ++j) {
    const Vec3 g = pre.V_inv * X[j];
    g_self -= g;
    k_neighbours[j] = g.norm();
    sum += k_neighbours[j];
  }
  sum += g_self.norm();
  const double half = 0.5 * omega * lambda * sum;
  for (int j = 0; j < count; ++j) k_neighbours[j] *= half;
  return half * g_self.norm();
}

Mat6 volumetric_dC(double K_v) {
  Mat6 C = Mat6::Zero();
  C.topLeftCorner<3, 3>().setConstant(K_v);
  return C;
}

}  // namespace demcp
