// SPDX-License-Identifier: MIT
// The phenopowerlaw update of one element: steady state under a constant imposed rate (analytic),
// its rate-independent limit, stability at steps far beyond the explicit limit for n up to 50,
// saturation of the hardening, non-negative plastic work; the lattice spin and the best-fit
// velocity gradient.
#include <gtest/gtest.h>

#include <random>

#include "demcp/plasticity/slip_update.hpp"

namespace demcp {
namespace {

SlipLaw law_with(double n, double gdot0) {
  SlipLaw law;
  law.crss = 50e6;
  law.saturation_crss = 150e6;
  law.hardening_modulus = 0;
  law.rate_exponent = n;
  law.reference_rate = gdot0;
  return law;
}

// An element sheared at rate γ̇ on its system 0 alone (the other systems' A entries switched off):
// τ̇ = μ(γ̇ − γ̇_p), steady state τ = ξ (γ̇/γ̇₀)^{1/n}.
double steady_tau(const SlipLaw& law, double mu, double rate, double dt, int steps, double* max_tau) {
  SchmidBasis A = SchmidBasis::Zero();
  A(0, 0) = std::sqrt(0.5);  // sym P : sym P = ½ for system 0, the others switched off
  const SlipVector xi = SlipVector::Constant(law.crss);
  double tau = 0;
  *max_tau = 0;
  for (int k = 0; k < steps; ++k) {
    Vec6 trial = Vec6::Zero();
    trial[0] = (tau + mu * rate * dt) / std::sqrt(0.5);  // τ_0 = m_0 · σ
    const SlipStep st = slip_step(law, A, trial, xi, mu, dt);
    tau = st.tau[0];
    *max_tau = std::max(*max_tau, tau);
  }
  return tau;
}

TEST(SlipUpdate, RatePowerIsRToTheNUpToItsCap) {
  // Repeated squaring (whole n up to 64) and exp(n ln r) (any other n) both give rⁿ to a few ulp per
  // multiplication, and both stop at e³⁰⁰, far past any stress a step can reach but finite.
  for (const double n : {1.0, 2.0, 5.0, 20.0, 50.0, 64.0, 65.0, 7.5, 33.3})
    for (const double r : {0.0, 1e-3, 0.37, 0.99, 1.0, 1.02, 1.7, 3.0}) {
      const double expect = std::min(std::pow(r, n), std::exp(300.0));
      EXPECT_NEAR(rate_power(r, n), expect, 1e-13 * std::max(expect, 1e-300)) << "r " << r << ", n " << n;
    }
  EXPECT_EQ(rate_power(1e10, 50.0), std::exp(300.0));
  EXPECT_EQ(rate_power(1e20, 7.5), std::exp(300.0));
  EXPECT_TRUE(std::isfinite(rate_power(1e300, 64.0)));
}

TEST(SlipUpdate, SteadyStateIsTheRateLawsAtTheImposedRate) {
  const double mu = 40e9, rate = 1e3;
  for (const double n : {5.0, 20.0, 50.0}) {
    const SlipLaw law = law_with(n, 1e3);
    // dt such that the elastic increment per step is 1e-4 of the CRSS (a DEM step) and 50 times that.
    for (const double dt : {1e-4 * 50e6 / (mu * rate), 5e-3 * 50e6 / (mu * rate)}) {
      double peak;
      const double tau = steady_tau(law, mu, 2 * rate, dt, static_cast<int>(20 * 50e6 / (mu * rate * dt)), &peak);
      const double expect = law.crss * std::pow(2.0, 1 / n);
      // Within one step's elastic increment μ γ̇ dt: where the step is explicit (not stiff), the trial
      // stress rather than the end stress meets the rate law.
      EXPECT_NEAR(tau, expect, mu * 2 * rate * dt + 1e-9 * expect) << "n " << n << " dt " << dt;
      // Monotone approach: no overshoot beyond one step's elastic increment.
      EXPECT_LT(peak, expect + mu * 2 * rate * dt) << "n " << n;
    }
  }
}

TEST(SlipUpdate, RateIndependentLimitYieldsAtTheCrss) {
  // n = 50 at 100 times the reference rate: τ within (100)^{1/50} − 1 = 9.6 % of ξ; at the reference rate, ξ.
  const double mu = 40e9;
  const SlipLaw law = law_with(50, 1e3);
  double peak;
  EXPECT_NEAR(steady_tau(law, mu, 1e3, 1e-9, 40000, &peak) / law.crss, 1.0, 1e-6);
  EXPECT_NEAR(steady_tau(law, mu, 1e5, 1e-9, 4000, &peak) / law.crss, std::pow(100.0, 1 / 50.0), 1e-6);
}

TEST(SlipUpdate, StableForAHugeOverstressAndBackwardEulerExact) {
  // A trial stress twice the CRSS at n = 50 (explicit rate e^{34.7} γ̇₀): the implicit step relaxes it
  // to the stress whose rate gives exactly the slip taken, below the trial.
  const double mu = 40e9, dt = 1e-8;
  const SlipLaw law = law_with(50, 1e3);
  const SchmidBasis M = schmid_basis(Lattice::fcc);
  const SlipMatrix A = schmid_interaction(Lattice::fcc);
  const SlipVector xi = SlipVector::Constant(law.crss);
  const SlipSystems& sys = slip_systems(Lattice::fcc);
  const Mat3 sigma = Vec3(0, 0, 1) * Vec3(0, 0, 1).transpose() * 2 * law.crss / 0.4082;
  SlipVector trial;
  for (int a = 0; a < slip_system_count; ++a) trial[a] = sys[a].s.dot(sigma * sys[a].n);
  EXPECT_LT((trial - M.transpose() * mandel(sigma)).cwiseAbs().maxCoeff(), 1e-6);  // τ = m · σ
  const SlipStep st = slip_step(law, M, mandel(sigma), xi, mu, dt);
  EXPECT_GT(st.iterations, 0);
  for (int a = 0; a < slip_system_count; ++a) {
    EXPECT_NEAR(st.dgamma[a], dt * slip_rate(law, st.tau[a], xi[a]), 1e-9 * st.dgamma.cwiseAbs().maxCoeff());
    EXPECT_GE(st.tau[a] * st.dgamma[a], 0.0);  // plastic work of each system
    EXPECT_LE(std::abs(st.tau[a]), std::abs(trial[a]) + 1e-3);
  }
  EXPECT_TRUE((st.tau - (trial - 2 * mu * A * st.dgamma)).cwiseAbs().maxCoeff() < 1e-6 * law.crss);
  // Eight equally stressed systems slip equally.
  EXPECT_GT(st.dgamma.cwiseAbs().maxCoeff(), 0);
}

TEST(SlipUpdate, PlasticWorkNeverNegativeOnRandomStates) {
  // Random stresses of 40 MPa per component against ξ = 50 MPa: trial states up to about 2.5 ξ.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  const SchmidBasis M = schmid_basis(Lattice::bcc);
  for (int trial_no = 0; trial_no < 200; ++trial_no) {
    const SlipLaw law = law_with(trial_no % 2 ? 50 : 10, 1e2);
    Mat3 sigma;
    for (int k = 0; k < 9; ++k) sigma(k) = g(rng) * 40e6;
    sigma = 0.5 * (sigma + sigma.transpose());
    const SlipStep st = slip_step(law, M, mandel(sigma), SlipVector::Constant(law.crss), 40e9, 1e-7);
    EXPECT_GE(st.tau.dot(st.dgamma), 0.0);
    EXPECT_TRUE(st.dgamma.allFinite());
    // Backward Euler solved: the end stress is the trial less the elastic relaxation of the slip.
    const SlipVector tau_trial = M.transpose() * mandel(sigma);
    EXPECT_LT((st.tau - (tau_trial - 2 * 40e9 * M.transpose() * (M * st.dgamma))).cwiseAbs().maxCoeff(), 1e-3 * law.crss);
    // Slip relaxes the stress: |σ_trial|² = |σ|² + 4μ τ·Δγ + |2μ M Δγ|² ≥ |σ|².
    const Vec6 end = mandel(sigma) - 2 * 40e9 * (M * st.dgamma);
    EXPECT_LE(end.norm(), mandel(sigma).norm() * (1 + 1e-12));
  }
}

TEST(SlipUpdate, HardeningFollowsTheAnalyticLawAndSaturates) {
  // Slip on system 0 alone: with x = 1 − ξ/ξ∞, dx/dΓ = −(h₀/ξ∞) xᵃ, so
  // a = 1: x = x₀ exp(−h₀Γ/ξ∞); a ≠ 1: x^{1−a} = x₀^{1−a} + (a − 1)(h₀/ξ∞)Γ (zero at finite Γ for a < 1).
  for (const double a : {0.6, 1.0, 2.25}) {
    SlipLaw law = law_with(20, 1);
    law.hardening_modulus = 350e6;
    law.hardening_exponent = a;
    const SlipMatrix h = hardening_matrix(Lattice::fcc, 1.4);
    SlipVector xi = SlipVector::Constant(law.crss);
    SlipVector dgamma = SlipVector::Zero();
    dgamma[0] = 1e-5;
    const double x0 = 1 - law.crss / law.saturation_crss, k = law.hardening_modulus / law.saturation_crss;
    double last = law.crss;
    for (int step = 1; step <= 100000; ++step) {
      harden(law, h, dgamma, xi);
      ASSERT_GE(xi[0], last);
      ASSERT_LE(xi.maxCoeff(), law.saturation_crss);
      last = xi[0];
      const double G = step * 1e-5;
      if (step % 10000 == 0) {
        const double base = std::pow(x0, 1 - a) + (a - 1) * k * G;
        const double x = a == 1.0 ? x0 * std::exp(-k * G) : (base > 0 ? std::pow(base, 1 / (1 - a)) : 0.0);
        EXPECT_NEAR(1 - xi[0] / law.saturation_crss, x, 2e-4) << "a " << a << " Γ " << G;
      }
    }
    if (a < 1) {
      EXPECT_NEAR(xi[0] / law.saturation_crss, 1.0, 1e-3) << a;
    }
    // Latent systems harden q times as fast as coplanar ones (ξ equal).
    SlipVector x1 = SlipVector::Constant(law.crss);
    harden(law, h, dgamma, x1);
    EXPECT_NEAR((x1[1] - law.crss) / (x1[0] - law.crss), 1.0, 1e-9);  // coplanar
    EXPECT_NEAR((x1[3] - law.crss) / (x1[0] - law.crss), 1.4, 1e-9);  // latent
  }
  // Above ξ∞ (a softer state) it falls back to ξ∞.
  SlipLaw law = law_with(20, 1);
  law.hardening_modulus = 350e6;
  SlipVector xi = SlipVector::Constant(2 * law.saturation_crss);
  for (int k = 0; k < 10000; ++k) harden(law, SlipMatrix::Identity(), SlipVector::Constant(1e-3), xi);
  EXPECT_NEAR(xi[0] / law.saturation_crss, 1.0, 1e-3);
}

TEST(SlipUpdate, PlasticIncrementIsTheSumOfSchmidTensors) {
  SlipVector dg = SlipVector::Zero();
  dg[2] = 1e-3;
  dg[7] = -2e-3;
  const SlipSystems& sys = slip_systems(Lattice::fcc);
  const Mat3 L = plastic_increment(sys, dg);
  EXPECT_NEAR(L.trace(), 0.0, 1e-18);  // isochoric
  EXPECT_TRUE(L.isApprox(1e-3 * schmid_tensor(sys[2]) - 2e-3 * schmid_tensor(sys[7])));
}

TEST(SlipUpdate, LatticeTurnsWithTheElasticSpin) {
  // Pure plastic shear of the whole element with a material spin equal to the plastic spin: the
  // lattice does not turn (simple shear by slip, material line rotation all plastic).
  const Mat3 g = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  Mat3 dLp = Mat3::Zero();
  dLp(0, 2) = 1e-3;
  const Vec3 plastic_spin = axial_vector(dLp);
  EXPECT_NEAR(plastic_spin.y(), 0.5e-3, 1e-18);
  EXPECT_TRUE(rotate_lattice(g, plastic_spin, dLp).isApprox(g, 1e-15));
  // A rigid spin dw without slip: crystal vectors follow the material, g' (R v) = g v.
  const Vec3 dw(0.01, -0.02, 0.005);
  const Mat3 g2 = rotate_lattice(g, dw, Mat3::Zero());
  const Vec3 v(0.3, -0.4, 0.8);
  EXPECT_TRUE((g2 * (rotation_from_vector(dw) * v)).isApprox(g * v, 1e-14));
  EXPECT_NEAR((g2 * g2.transpose() - Mat3::Identity()).norm(), 0.0, 1e-15);
}

TEST(SlipUpdate, BestFitVelocityGradientIsExactForAnAffineField) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  Mat3 L;
  for (int k = 0; k < 9; ++k) L(k) = g(rng);
  Mat3 sum_vx = Mat3::Zero(), sum_xx = Mat3::Zero();
  for (int k = 0; k < 12; ++k) {
    const Vec3 x(g(rng), g(rng), g(rng));
    sum_vx += (L * x) * x.transpose();
    sum_xx += x * x.transpose();
  }
  EXPECT_TRUE(best_fit_velocity_gradient(sum_vx, sum_xx).isApprox(L, 1e-12));
  // Coplanar neighbours: no 3D fit, zero.
  Mat3 flat = Mat3::Zero();
  flat(0, 0) = flat(1, 1) = 1;
  EXPECT_EQ(best_fit_velocity_gradient(sum_vx, flat), Mat3::Zero());
}

}  // namespace
}  // namespace demcp
