// SPDX-License-Identifier: MIT
// Many-body local-strain correction (docs/derivations.md §2.3 eq. 2.3) against §8 T10: forces are the exact
// negative gradient of the energy, momentum and angular momentum are conserved, the energy is
// objective, and under affine strain it is the continuum ½Ω E:ΔC:E.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "demcp/manybody/local_strain_energy.hpp"

namespace demcp {
namespace {

constexpr double omega = 0.7;
constexpr int n_nb = 10;

// Cubic Voigt stiffness, built here rather than by the code under test.
Mat6 cubic(double C11, double C12, double C44) {
  Mat6 C = Mat6::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C(i, j) = i == j ? C11 : C12;
  for (int i = 3; i < 6; ++i) C(i, i) = C44;
  return C;
}

// E:C:E for the cubic tensor C_ijkl = C12 δij δkl + C44(δik δjl + δil δjk)
// + (C11 − C12 − 2C44) Σ_a δia δja δka δla, contracted in tensor form (no Voigt factors).
double cubic_contraction(const Mat3& E, double C11, double C12, double C44) {
  const double tr = E.trace();
  return C12 * tr * tr + 2 * C44 * E.squaredNorm() +
         (C11 - C12 - 2 * C44) * E.diagonal().squaredNorm();
}

struct Neighbourhood {
  std::vector<Vec3> X, x;
};

// T10: 10 random neighbours at distance 0.9–1.1, current positions perturbed by up to `perturb`.
Neighbourhood random_neighbourhood(unsigned seed, double perturb) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Neighbourhood nb;
  for (int j = 0; j < n_nb; ++j) {
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    nb.X.push_back((1.0 + 0.1 * u(rng)) * dir);
    nb.x.push_back(nb.X.back() + perturb * Vec3(u(rng), u(rng), u(rng)));
  }
  return nb;
}

double energy(const Neighbourhood& nb, const ManyBodyPrecompute& pre, const Mat6& dC) {
  std::array<Vec3, n_nb> f;
  return manybody_energy_forces(nb.X.data(), nb.x.data(), n_nb, pre, omega, dC, f.data());
}

// dE/dt at t = 0 of e(t): the central difference (T10, h = 1e-6), or the five-point stencil whose
// O(h⁴) truncation allows h = 1e-4 and so keeps round-off small at large strain.
enum class Stencil { central, five_point };
template <class Fn>
double derivative(Fn e, double h, Stencil stencil) {
  if (stencil == Stencil::central) return (e(h) - e(-h)) / (2 * h);
  return (8 * (e(h) - e(-h)) - (e(2 * h) - e(-2 * h))) / (12 * h);
}

// Forces against −∂E/∂x of each neighbour and of element i itself, to 1e-10 absolute (T10): with
// forces up to order 1, central differences at h = 1e-6 leave h²·E⁽³⁾/6 ≈ 1e-12 of truncation and
// about Ω|S|·1e-16/h ≈ 1e-11 of round-off.
void expect_forces_are_energy_gradient(const Mat6& dC, double perturb, unsigned seed, double h,
                                       Stencil stencil) {
  const Neighbourhood nb = random_neighbourhood(seed, perturb);
  const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
  ASSERT_TRUE(pre.valid);
  std::array<Vec3, n_nb> f;
  manybody_energy_forces(nb.X.data(), nb.x.data(), n_nb, pre, omega, dC, f.data());
  double f_max = 0.0;
  Vec3 f_sum = Vec3::Zero();
  for (int j = 0; j < n_nb; ++j) {
    f_max = std::max(f_max, f[j].norm());
    f_sum += f[j];
    for (int c = 0; c < 3; ++c) {
      const double dE = derivative(
          [&](double t) {
            Neighbourhood moved = nb;
            moved.x[j](c) += t;
            return energy(moved, pre, dC);
          },
          h, stencil);
      EXPECT_NEAR(f[j](c), -dE, 1e-10) << "neighbour " << j << " axis " << c;
    }
  }
  ASSERT_GT(f_max, 1e-2);  // the check is not vacuous
  // Moving element i by t shifts every x_ij by −t: −∂E/∂x_i must equal f_i = −Σ_j f_j
  // (momentum conservation: E_i depends on relative positions only).
  for (int c = 0; c < 3; ++c) {
    const double dE = derivative(
        [&](double t) {
          Neighbourhood moved = nb;
          for (Vec3& v : moved.x) v(c) -= t;
          return energy(moved, pre, dC);
        },
        h, stencil);
    EXPECT_NEAR(-f_sum(c), -dE, 1e-10) << "element axis " << c;
  }
}

TEST(ManyBodyLocalStrain, ForcesAreEnergyGradientT10) {
  expect_forces_are_energy_gradient(cubic(17.6, 46, 0), 0.01, 10, 1e-6, Stencil::central);
}

// Non-zero ΔC44 exercises the engineering-shear Voigt factors; a larger perturbation exercises
// the finite-strain (geometric) part of the force.
TEST(ManyBodyLocalStrain, ForcesAreEnergyGradientFullCubicLargeStrain) {
  expect_forces_are_energy_gradient(cubic(17.6, 46, 30), 0.08, 11, 1e-4, Stencil::five_point);
  expect_forces_are_energy_gradient(volumetric_dC(46), 0.08, 12, 1e-4, Stencil::five_point);
}

// The torque about element i, Σ x_ij × f_j, vanishes: with f_i at x_i the pair of forces conserves
// angular momentum. Relative to Σ|x_ij||f_j|, round-off level.
TEST(ManyBodyLocalStrain, ConservesAngularMomentum) {
  for (unsigned seed : {20u, 21u, 22u}) {
    const Neighbourhood nb = random_neighbourhood(seed, 0.05);
    const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
    std::array<Vec3, n_nb> f;
    manybody_energy_forces(nb.X.data(), nb.x.data(), n_nb, pre, omega, cubic(17.6, 46, 30),
                           f.data());
    Vec3 torque = Vec3::Zero();
    double scale = 0.0;
    for (int j = 0; j < n_nb; ++j) {
      torque += nb.x[j].cross(f[j]);
      scale += nb.x[j].norm() * f[j].norm();
    }
    ASSERT_GT(scale, 1e-3);
    EXPECT_LT(torque.norm(), 1e-12 * scale);
  }
}

// Rotating the deformed state rigidly leaves E_i unchanged and rotates the forces with it.
TEST(ManyBodyLocalStrain, ObjectiveUnderRigidRotation) {
  const Mat6 dC = cubic(17.6, 46, 0);
  const Neighbourhood nb = random_neighbourhood(30, 0.01);
  const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
  std::array<Vec3, n_nb> f, f_rot;
  const double e0 =
      manybody_energy_forces(nb.X.data(), nb.x.data(), n_nb, pre, omega, dC, f.data());
  const Mat3 R = Eigen::AngleAxisd(1.3, Vec3(0.3, -1.0, 2.0).normalized()).toRotationMatrix();
  Neighbourhood rotated = nb;
  for (Vec3& v : rotated.x) v = R * v;
  const double e1 = manybody_energy_forces(rotated.X.data(), rotated.x.data(), n_nb, pre, omega, dC,
                                           f_rot.data());
  ASSERT_GT(std::abs(e0), 1e-8);
  EXPECT_NEAR(e1, e0, 1e-12 * std::abs(e0));
  for (int j = 0; j < n_nb; ++j) EXPECT_LT((f_rot[j] - R * f[j]).norm(), 1e-12 * f[j].norm());
}

// A pure rotation of the reference neighbourhood is strain free: no energy, no force.
TEST(ManyBodyLocalStrain, RigidRotationIsStrainFree) {
  Neighbourhood nb = random_neighbourhood(40, 0.0);
  const Mat3 R = Eigen::AngleAxisd(0.9, Vec3(1.0, 1.0, -0.5).normalized()).toRotationMatrix();
  for (int j = 0; j < n_nb; ++j) nb.x[j] = R * nb.X[j];
  const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
  std::array<Vec3, n_nb> f;
  const double e = manybody_energy_forces(nb.X.data(), nb.x.data(), n_nb, pre, omega,
                                          cubic(17.6, 46, 30), f.data());
  EXPECT_NEAR(e, 0.0, 1e-25);
  for (const Vec3& fj : f) EXPECT_LT(fj.norm(), 1e-13);
}

// Affine deformation x = F X: the fit recovers F on any packing, so E_i = ½Ω E:ΔC:E with the
// Green–Lagrange E, exactly (round-off only), compared with a tensor-form contraction.
TEST(ManyBodyLocalStrain, AffineFiniteStrainEnergyExact) {
  std::mt19937_64 rng(50);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (unsigned seed : {51u, 52u, 53u}) {
    Neighbourhood nb = random_neighbourhood(seed, 0.0);
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) F(i, k) += 0.05 * u(rng);
    for (int j = 0; j < n_nb; ++j) nb.x[j] = F * nb.X[j];
    const Mat3 E = 0.5 * (F.transpose() * F - Mat3::Identity());
    const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
    const double expected = 0.5 * omega * cubic_contraction(E, 17.6, 46, 30);
    EXPECT_NEAR(energy(nb, pre, cubic(17.6, 46, 30)), expected, 1e-12 * std::abs(expected));
    const double tr = E.trace();
    const double expected_vol = 0.5 * omega * 46 * tr * tr;
    EXPECT_NEAR(energy(nb, pre, volumetric_dC(46)), expected_vol, 1e-12 * expected_vol);
  }
}

// Small strain: E_i = ½Ω ε:ΔC:ε + O(|ε|³), because E_GL = ε + ½εᵀε. Scaling ε by 1/10 must scale
// the remainder by 1/1000 (up to the O(|ε|⁴) term, a relative 1e-2 at s = 1e-2).
double small_strain_remainder_ratio(const Mat6& dC, double (*linear)(const Mat3&)) {
  Mat3 eps_hat;
  eps_hat << 0.6, 0.3, -0.2, 0.3, -0.4, 0.5, -0.2, 0.5, 0.9;
  Neighbourhood nb = random_neighbourhood(60, 0.0);
  const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
  double remainder[2];
  const double s[2] = {1e-2, 1e-3};
  for (int k = 0; k < 2; ++k) {
    const Mat3 eps = s[k] * eps_hat;
    for (int j = 0; j < n_nb; ++j) nb.x[j] = (Mat3::Identity() + eps) * nb.X[j];
    remainder[k] = energy(nb, pre, dC) - 0.5 * omega * linear(eps);
  }
  return remainder[0] / remainder[1];
}

TEST(ManyBodyLocalStrain, AffineSmallStrainLeadingOrder) {
  const double r_cubic = small_strain_remainder_ratio(
      cubic(17.6, 46, 0), [](const Mat3& e) { return cubic_contraction(e, 17.6, 46, 0); });
  EXPECT_NEAR(r_cubic, 1000.0, 20.0);
  const double r_vol = small_strain_remainder_ratio(
      volumetric_dC(46), [](const Mat3& e) { return 46 * e.trace() * e.trace(); });
  EXPECT_NEAR(r_vol, 1000.0, 20.0);
}

// ΔC = K_v I⊗I has eigenvalue 3K_v on v = (1,1,1,0,0,0) (the volumetric mode) and 0 on the five
// deviatoric modes orthogonal to v, a complete eigenbasis, so it is PSD for K_v ≥ 0.
TEST(ManyBodyLocalStrain, VolumetricStiffnessIsPsd) {
  const double K_v = 46;
  const Mat6 C = volumetric_dC(K_v);
  Vec6 v;
  v << 1, 1, 1, 0, 0, 0;
  EXPECT_LT((C * v - 3 * K_v * v).norm(), 1e-12);
  Vec6 d1, d2;
  d1 << 1, -1, 0, 0, 0, 0;
  d2 << 1, 1, -2, 0, 0, 0;
  EXPECT_LT((C * d1).norm(), 1e-12);
  EXPECT_LT((C * d2).norm(), 1e-12);
  for (int i = 3; i < 6; ++i) EXPECT_LT((C * Vec6::Unit(i)).norm(), 1e-12);
}

void expect_inert(const std::vector<Vec3>& X, const std::vector<Vec3>& x) {
  const int n = static_cast<int>(X.size());
  const ManyBodyPrecompute pre = manybody_precompute(X.data(), n);
  EXPECT_FALSE(pre.valid);
  EXPECT_EQ(pre.V_inv, Mat3::Zero());
  std::vector<Vec3> f(X.size(), Vec3::Constant(std::nan("")));
  EXPECT_EQ(manybody_energy_forces(X.data(), x.data(), n, pre, omega, cubic(17.6, 46, 0), f.data()),
            0.0);
  for (const Vec3& fj : f) EXPECT_EQ(fj, Vec3::Zero());
}

// Fewer than 3 neighbours, or coplanar ones, switch the correction off (docs/derivations.md §2.3).
TEST(ManyBodyLocalStrain, DegenerateNeighbourhoodContributesNothing) {
  const Neighbourhood nb = random_neighbourhood(70, 0.01);
  expect_inert({nb.X[0], nb.X[1]}, {nb.x[0], nb.x[1]});
  const std::vector<Vec3> plane = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0.2, 0),
                                   Vec3(0.3, -1, 0), Vec3(0.7, 0.7, 0)};
  std::vector<Vec3> moved = plane;
  for (Vec3& v : moved) v += Vec3(0.0, 0.0, 0.01);
  expect_inert(plane, moved);
}

TEST(ManyBodyLocalStrain, StrainEigenvalueBoundOfCubicDeltaC) {
  // docs/derivations.md §2.3: Cu's ΔC = (17.6, 46.0, 0) has eigenvalues 109.6
  // (volumetric) and −28.4 (tetragonal).
  EXPECT_NEAR(strain_eigenvalue_bound(cubic(17.6, 46.0, 0.0)), 109.6, 1e-12);
  EXPECT_NEAR(strain_eigenvalue_bound(cubic(1.0, 0.2, 3.0)), 6.0, 1e-12);  // shear: 2·C44
  EXPECT_NEAR(strain_eigenvalue_bound(cubic(1.0, 3.0, 0.1)), 7.0, 1e-12);
}

TEST(ManyBodyLocalStrain, StiffnessBoundCoversTheHessianRows) {
  // Hessian of the term at its reference by central differences of the forces, self element last.
  const Neighbourhood nb = random_neighbourhood(5, 0.0);
  const ManyBodyPrecompute pre = manybody_precompute(nb.X.data(), n_nb);
  const Mat6 dC = cubic(17.6, 46.0, 3.0);
  const int n = 3 * (n_nb + 1);
  const auto forces = [&](const std::vector<Vec3>& x) {
    std::array<Vec3, n_nb> f;
    manybody_energy_forces(nb.X.data(), x.data(), n_nb, pre, omega, dC, f.data());
    Eigen::VectorXd out(n);
    Vec3 self = Vec3::Zero();
    for (int j = 0; j < n_nb; ++j) {
      out.segment<3>(3 * j) = f[j];
      self -= f[j];
    }
    out.segment<3>(3 * n_nb) = self;
    return out;
  };
  const double h = 1e-6;
  Eigen::MatrixXd H(n, n);
  for (int c = 0; c < n; ++c) {
    std::vector<Vec3> plus = nb.X, minus = nb.X;
    const int a = c / 3, axis = c % 3;
    for (int j = 0; j < n_nb; ++j) {
      // Moving neighbour a moves its vector; moving the element itself moves every vector back.
      const double sign = a == n_nb ? -1.0 : (j == a ? 1.0 : 0.0);
      plus[j][axis] += sign * h;
      minus[j][axis] -= sign * h;
    }
    H.col(c) = -(forces(plus) - forces(minus)) / (2 * h);
  }
  std::array<double, n_nb> k_nb;
  const double k_self =
      manybody_stiffness_bound(nb.X.data(), n_nb, pre, omega, strain_eigenvalue_bound(dC), k_nb.data());
  double largest_bound = 0;
  for (int a = 0; a <= n_nb; ++a) {
    const double k = a == n_nb ? k_self : k_nb[a];
    largest_bound = std::max(largest_bound, 2 * k);
    for (int r = 0; r < 3; ++r) EXPECT_LE(H.row(3 * a + r).cwiseAbs().sum(), 2 * k * (1 + 1e-6)) << "element " << a;
  }
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (H + H.transpose())).eigenvalues().maxCoeff();
  EXPECT_GT(lambda_max, 0.0);
  EXPECT_LE(lambda_max, largest_bound * (1 + 1e-6));
}

}  // namespace
}  // namespace demcp
