// SPDX-License-Identifier: MIT
#include "demcp/plasticity/slip_update.hpp"

#include <algorithm>

namespace demcp {

namespace {

struct Residual {
  SlipVector r, tau;
  double norm;
};

Residual residual(const SlipLaw& law, const SlipMatrix& A2mu, const SlipVector& tau_trial, const SlipVector& xi,
                  const SlipVector& x, double dt) {
  Residual out;
  out.tau = tau_trial - A2mu * x;
  for (int a = 0; a < slip_system_count; ++a) out.r[a] = x[a] - dt * slip_rate(law, out.tau[a], xi[a]);
  out.norm = out.r.cwiseAbs().maxCoeff();
  return out;
}

}  // namespace

SlipStep slip_step(const SlipLaw& law, const SlipMatrix& A, const SlipVector& tau_trial, const SlipVector& xi,
                   double mu, double dt) {
  SlipStep out;
  out.iterations = 0;
  double stiffness = 0;
  for (int a = 0; a < slip_system_count; ++a) {
    out.dgamma[a] = dt * slip_rate(law, tau_trial[a], xi[a]);
    stiffness = std::max(stiffness, dt * slip_rate_slope(law, tau_trial[a], xi[a]) * mu);
  }
  if (stiffness < 1e-3) {
    out.tau = tau_trial - 2 * mu * (A * out.dgamma);
    return out;
  }
  const SlipMatrix A2mu = 2 * mu * A;
  SlipVector x = SlipVector::Zero();
  Residual res = residual(law, A2mu, tau_trial, xi, x, dt);
  // Converged when the residual is 1e-10 of the slip. The first Newton step is never zero here (the
  // element is stiff only where some system slips). Far over-stressed trial states (τ_trial several
  // times ξ) take about n ln(τ_trial/τ) iterations, since each lowers the stress by about 1/n of
  // itself; a run's trial states are one step's elastic increment past the last and take a few.
  for (int it = 0; it < 1000 && (it == 0 || res.norm > 1e-10 * x.cwiseAbs().maxCoeff()); ++it) {
    SlipMatrix J = SlipMatrix::Identity();
    for (int a = 0; a < slip_system_count; ++a)
      J.row(a) += dt * slip_rate_slope(law, res.tau[a], xi[a]) * A2mu.row(a);
    const SlipVector dx = J.partialPivLu().solve(-res.r);
    double step = 1.0;
    Residual trial = residual(law, A2mu, tau_trial, xi, x + dx, dt);
    while (trial.norm > res.norm && step > 1e-6) {
      step *= 0.5;
      trial = residual(law, A2mu, tau_trial, xi, x + step * dx, dt);
    }
    x += step * dx;
    res = trial;
    out.iterations = it + 1;
  }
  out.dgamma = x;
  out.tau = res.tau;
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
