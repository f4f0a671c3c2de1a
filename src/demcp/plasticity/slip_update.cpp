// SPDX-License-Identifier: MIT
#include "demcp/plasticity/slip_update.hpp"

#include <algorithm>

namespace demcp {

SlipStep slip_step(const SlipLaw& law, const SchmidBasis& M, const Vec6& sigma_trial, const SlipVector& xi,
                   double mu, double dt) {
  using Mat66 = Eigen::Matrix<double, 6, 6>;
  SlipStep out;
  out.iterations = 0;
  Vec6 sigma = sigma_trial;
  SlipVector tau = M.transpose() * sigma, slope;
  // Δγ and dt ∂γ̇/∂τ = n Δγ/τ (≥ 0) of every system at the stress σ (one rate_power each).
  auto rates = [&] {
    for (int a = 0; a < slip_system_count; ++a) {
      out.dgamma[a] = dt * slip_rate(law, tau[a], xi[a]);
      slope[a] = tau[a] == 0 ? 0.0 : law.rate_exponent * out.dgamma[a] / tau[a];
    }
  };
  rates();
  if (slope.maxCoeff() * mu < 1e-3) {
    out.tau = tau - 2 * mu * (M.transpose() * (M * out.dgamma));
    return out;
  }
  // Converged when the stress residual is 1e-12 of the trial stress or of the smallest ξ.
  const double tol = 1e-12 * std::max(sigma_trial.cwiseAbs().maxCoeff(), xi.minCoeff());
  for (int it = 0; it < 2000; ++it) {
    const Vec6 R = sigma - sigma_trial + 2 * mu * (M * out.dgamma);
    if (R.cwiseAbs().maxCoeff() <= tol) break;
    // J = I + 2μ Σ_α dt ∂γ̇_α/∂τ m_α m_αᵀ, built from the systems that slip (a rank-one update each).
    Mat66 J = Mat66::Identity();
    for (int a = 0; a < slip_system_count; ++a)
      if (slope[a] > 0) J.noalias() += (2 * mu * slope[a]) * M.col(a) * M.col(a).transpose();
    sigma -= J.llt().solve(R);
    tau = M.transpose() * sigma;
    rates();
    out.iterations = it + 1;
  }
  out.tau = tau;
  return out;
}

void harden(const SlipLaw& law, const SlipMatrix& h, const SlipVector& dgamma, SlipVector& xi) {
  const SlipVector weighted = h * dgamma.cwiseAbs();
  for (int a = 0; a < slip_system_count; ++a) {
    const double next = xi[a] + hardening_slope(law, xi[a]) * weighted[a];
    const bool crossed = (xi[a] - law.saturation_crss) * (next - law.saturation_crss) < 0;
    xi[a] = crossed ? law.saturation_crss : next;
  }
}

Mat3 plastic_increment(const SlipSystems& systems, const SlipVector& dgamma) {
  Mat3 L = Mat3::Zero();
  for (int a = 0; a < slip_system_count; ++a) L += dgamma[a] * schmid_tensor(systems[a]);
  return L;
}

Mat3 rotation_from_vector(const Vec3& w) {
  const double angle = w.norm();
  if (angle == 0) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace demcp
