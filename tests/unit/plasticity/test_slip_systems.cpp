// SPDX-License-Identifier: MIT
// Slip systems of FCC and BCC: geometry, Schmid factors along the standard axes, the interaction and
// hardening matrices.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "demcp/plasticity/slip_systems.hpp"

namespace demcp {
namespace {

const Lattice lattices[] = {Lattice::fcc, Lattice::bcc};

TEST(SlipSystems, UnitDirectionsOrthogonalToTheirNormals) {
  for (const Lattice l : lattices)
    for (const SlipSystem& sys : slip_systems(l)) {
      EXPECT_NEAR(sys.s.norm(), 1.0, 1e-15);
      EXPECT_NEAR(sys.n.norm(), 1.0, 1e-15);
      EXPECT_NEAR(sys.s.dot(sys.n), 0.0, 1e-15);
    }
}

TEST(SlipSystems, TwelveDistinctSystemsOfTheRightFamily) {
  // FCC: planes {111} (all |components| 1/√3), directions <110>; BCC the other way round.
  for (const Lattice l : lattices) {
    const SlipSystems& sys = slip_systems(l);
    for (int a = 0; a < slip_system_count; ++a) {
      const Vec3 f111 = l == Lattice::fcc ? sys[a].n : sys[a].s;
      const Vec3 f110 = l == Lattice::fcc ? sys[a].s : sys[a].n;
      EXPECT_NEAR(f111.cwiseAbs().minCoeff(), 1 / std::sqrt(3.0), 1e-15);
      EXPECT_NEAR(f110.cwiseAbs().maxCoeff(), 1 / std::sqrt(2.0), 1e-15);
      EXPECT_NEAR(f110.cwiseAbs().minCoeff(), 0.0, 1e-15);
      for (int b = 0; b < a; ++b) {
        const Mat3 Pa = schmid_tensor(sys[a]), Pb = schmid_tensor(sys[b]);
        EXPECT_GT((Pa - Pb).norm(), 0.1);  // not the same system,
        EXPECT_GT((Pa + Pb).norm(), 0.1);  // nor the same with the opposite sense
      }
    }
  }
}

TEST(SlipSystems, FccOrderIsDamasks) {
  // B2 first, D6 last (DAMASK lattice.f90).
  const SlipSystems& sys = slip_systems(Lattice::fcc);
  EXPECT_TRUE(sys[0].s.isApprox(Vec3(0, 1, -1).normalized()));
  EXPECT_TRUE(sys[0].n.isApprox(Vec3(1, 1, 1).normalized()));
  EXPECT_TRUE(sys[11].s.isApprox(Vec3(-1, -1, 0).normalized()));
  EXPECT_TRUE(sys[11].n.isApprox(Vec3(-1, 1, -1).normalized()));
}

// Largest |m| along an axis and how many systems share it.
std::pair<double, int> max_schmid(Lattice l, const Vec3& axis) {
  std::vector<double> m;
  for (const SlipSystem& sys : slip_systems(l)) m.push_back(std::abs(schmid_factor(sys, axis)));
  const double top = *std::max_element(m.begin(), m.end());
  return {top, static_cast<int>(std::count_if(m.begin(), m.end(), [&](double v) { return v > top - 1e-12; }))};
}

TEST(SlipSystems, SchmidFactorsOfTheStandardAxes) {
  // cos φ cos λ is symmetric in plane and direction, so FCC and BCC agree.
  struct Case {
    Vec3 axis;
    double m;
    int count;
  };
  const Case cases[] = {{Vec3(0, 0, 1), 1 / std::sqrt(6.0), 8},
                        {Vec3(0, 1, 1), 1 / std::sqrt(6.0), 4},
                        {Vec3(1, 1, 1), std::sqrt(2.0) / 3 / std::sqrt(3.0), 6},
                        {Vec3(1, 2, 3), 0.0, 1}};  // its value is checked below
  for (const Lattice l : lattices)
    for (const Case& c : cases) {
      const auto [m, count] = max_schmid(l, c.axis);
      EXPECT_EQ(count, c.count) << c.axis.transpose();
      if (c.count != 1) {
        EXPECT_NEAR(m, c.m, 1e-12) << c.axis.transpose();
      }
    }
  EXPECT_NEAR(max_schmid(Lattice::fcc, Vec3(0, 0, 1)).first, 0.4082, 5e-5);
  EXPECT_NEAR(max_schmid(Lattice::fcc, Vec3(1, 1, 1)).first, 0.2722, 5e-5);
  EXPECT_NEAR(max_schmid(Lattice::fcc, Vec3(1, 2, 3)).first, 0.4666, 5e-5);
  EXPECT_NEAR(max_schmid(Lattice::bcc, Vec3(1, 2, 3)).first, 0.4666, 5e-5);
}

TEST(SlipSystems, InteractionIsTheGramMatrixOfTheSymmetricSchmidTensors) {
  for (const Lattice l : lattices) {
    const SlipMatrix A = schmid_interaction(l);
    const SchmidBasis M = schmid_basis(l);
    const SlipSystems& sys = slip_systems(l);
    for (int a = 0; a < slip_system_count; ++a)
      for (int b = 0; b < slip_system_count; ++b) {
        const Mat3 Pa = schmid_tensor(sys[a]), Pb = schmid_tensor(sys[b]);
        EXPECT_NEAR(A(a, b), (0.5 * (Pa + Pa.transpose())).cwiseProduct(0.5 * (Pb + Pb.transpose())).sum(), 1e-15);
      }
    EXPECT_TRUE((M * M.transpose()).isApprox(Eigen::Matrix<double, 6, 6>(M * M.transpose()).transpose()));
    EXPECT_TRUE(A.isApprox(A.transpose(), 1e-15));
    for (int a = 0; a < slip_system_count; ++a) EXPECT_NEAR(A(a, a), 0.5, 1e-15);
    // Five independent deviatoric strain modes span the twelve systems: rank 5.
    Eigen::SelfAdjointEigenSolver<SlipMatrix> eig(A);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12);
    int rank = 0;
    for (int k = 0; k < slip_system_count; ++k) rank += eig.eigenvalues()[k] > 1e-10;
    EXPECT_EQ(rank, 5);
  }
}

TEST(SlipSystems, HardeningMatrixSelfAndCoplanarOneLatentQ) {
  const SlipMatrix h = hardening_matrix(Lattice::fcc, 1.4);
  for (int a = 0; a < slip_system_count; ++a)
    for (int b = 0; b < slip_system_count; ++b) EXPECT_EQ(h(a, b), a / 3 == b / 3 ? 1.0 : 1.4) << a << " " << b;
  // BCC: (1 -1 0) carries systems 3 and 6, (0 1 1) 4 and 7 (FEPX numbering from 1).
  const SlipMatrix hb = hardening_matrix(Lattice::bcc, 1.4);
  EXPECT_EQ(hb(2, 5), 1.0);
  EXPECT_EQ(hb(3, 6), 1.0);
  EXPECT_EQ(hb(0, 1), 1.4);
  int coplanar = 0;
  for (int a = 0; a < slip_system_count; ++a)
    for (int b = 0; b < slip_system_count; ++b) coplanar += hb(a, b) == 1.0;
  EXPECT_EQ(coplanar, 12 + 12);  // six planes with two directions each
}

}  // namespace
}  // namespace demcp
