// SPDX-License-Identifier: MIT
// The slip stage on a periodic FCC lattice: bonds whose references were carried by a plastic
// deformation carry no force once the lattice has deformed by it (they keep only elastic strain);
// the lattice turns with a rigid spin of the neighbourhood; the neighbourhood smoothing is
// self-adjoint and keeps uniform fields, so the work of slip is the energy the bonds give up; the
// bonds model does not touch any of it.
#include <gtest/gtest.h>

#include <random>

#include "../../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/dynamics/step.hpp"

using namespace demcp;

namespace {

System slip_lattice() {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
  fixtures::set_force_stiffness(s, 1.0, 0.4);
  s.model.plasticity.enabled = true;
  s.model.plasticity.law.crss = 1e9;  // far above any stress here: no slip of its own
  s.model.plasticity.law.reference_rate = 1.0;
  backend::setup_slip(s);
  return s;
}

void deform(System& s, const Mat3& F) {
  for (Vec3& x : s.elements.x) x = F * x;
  s.cell.H = F * s.cell.H;
}

double largest_bond_force(const System& s) {
  double f = 0;
  for (std::uint32_t b = 0; b < s.bonds.size(); ++b) f = std::max(f, s.bonds.force_j[b].norm());
  return f;
}

TEST(SlipStage, BondsCarriedByThePlasticDeformationStayForceFree) {
  // Slip γ = 1e-3 on FCC system B4 everywhere, then the lattice sheared by it: without carrying, the
  // bonds load elastically; carried, their forces are second order in γ.
  const SlipSystems& sys = slip_systems(Lattice::fcc);
  const Mat3 dLp = 1e-3 * schmid_tensor(sys[1]);
  for (bool carry : {false, true}) {
    System s = slip_lattice();
    backend::evaluate_bonds(s);
    ASSERT_LT(largest_bond_force(s), 1e-12);
    if (carry) {
      for (Mat3& d : s.slip.dLp) d = dLp;
      backend::carry_bond_references(s);
    }
    deform(s, Mat3::Identity() + dLp);
    backend::evaluate_bonds(s);
    const double f = largest_bond_force(s);
    // Unit stiffness and lattice constant: O(γ) = 1e-3 N loading without, O(γ²) = 1e-6 N with.
    if (carry) {
      EXPECT_LT(f, 1e-6);
    } else {
      EXPECT_GT(f, 1e-4);
    }
  }
}

TEST(SlipStage, LatticeTurnsWithARigidSpinOfTheNeighbourhood) {
  System s = slip_lattice();
  const Vec3 w(0.3, -0.2, 0.5);  // rad/s
  for (std::size_t e = 0; e < s.elements.size(); ++e) s.elements.v[e] = w.cross(s.elements.x[e]);
  backend::evaluate_bonds(s);
  const Mat3 g0 = s.slip_state.lattice[0];
  // Periodic images break v = ω × x across the boundary: take an element whose bonds are all inside.
  std::size_t inner = 0;
  for (std::size_t e = 0; e < s.elements.size(); ++e) {
    bool inside = true;
    for (std::uint32_t k = s.adjacency.offset[e]; k < s.adjacency.offset[e + 1]; ++k)
      inside &= s.bonds.image[s.adjacency.entries[k] >> 1] == std::array<std::int8_t, 3>{0, 0, 0};
    if (inside) {
      inner = e;
      break;
    }
  }
  backend::slip_stage(s);
  const Mat3 expect = g0 * rotation_from_vector(s.dt * w).transpose();
  EXPECT_LT((s.slip_state.lattice[inner] - expect).norm(), 1e-12);
  EXPECT_LT(s.slip_state.gamma[inner].cwiseAbs().maxCoeff(), 1e-300);
}

TEST(SlipStage, SlipRelaxesAStressedLatticeAndDoesPositiveWork) {
  // A shear strain on the (111)[-101] system, a CRSS below its resolved stress: the elements slip
  // on it in the sense of the stress, and the work Σ τ Δγ V is positive.
  System s = slip_lattice();
  const SlipSystems& sys = slip_systems(Lattice::fcc);
  deform(s, Mat3::Identity() + 2e-3 * 0.5 * (schmid_tensor(sys[1]) + schmid_tensor(sys[1]).transpose()));
  backend::evaluate_bonds(s);
  for (auto& xi : s.slip_state.crss) xi.setConstant(2e-4);  // below the resolved stress, by a factor 1-3
  s.model.plasticity.law.rate_exponent = 20;
  s.dt = 1e-3;
  backend::slip_stage(s);
  EXPECT_GT(s.slip_state.gamma[0][1], 0.0);
  EXPECT_GT(backend::plastic_work(s), 0.0);
  // The element does not slip past the stress it relaxes: at most the imposed shear.
  EXPECT_LT(s.slip_state.gamma[0].cwiseAbs().sum(), 2 * 2e-3);
}

// A lattice whose coordination varies (every fifth bond failed) and whose elements are displaced at
// random by 1e-3 of the lattice constant, so that element stresses and smoothing weights differ.
System disordered_slip_lattice(std::mt19937& rng, double shear_stiffness = 0.4) {
  System s = slip_lattice();
  fixtures::set_force_stiffness(s, 1.0, shear_stiffness);
  for (std::uint32_t b = 0; b < s.bonds.size(); b += 5) s.bonds.state[b] = BondState::failed;
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (Vec3& x : s.elements.x) x += Vec3(u(rng), u(rng), u(rng));
  backend::evaluate_bonds(s);
  backend::slip_stage(s);  // sets the smoothing weights; ξ = 1e9: no slip
  return s;
}

double inner(const System& s, const std::vector<Mat3>& a, const std::vector<Mat3>& b) {
  double sum = 0;
  for (std::size_t e = 0; e < a.size(); ++e) sum += s.slip.volume[e] * (a[e].array() * b[e].array()).sum();
  return sum;
}

TEST(SlipStage, SmoothingIsSelfAdjointKeepsUniformFieldsAndDoesNotAmplify) {
  std::mt19937 rng(7);
  const System s = disordered_slip_lattice(rng);
  const std::size_t n = s.elements.size();
  std::normal_distribution<double> g;
  std::vector<Mat3> a(n), b(n), scratch(n);
  for (std::size_t e = 0; e < n; ++e)
    for (int k = 0; k < 9; ++k) a[e](k / 3, k % 3) = g(rng), b[e](k / 3, k % 3) = g(rng);
  std::vector<Mat3> Sa = a, Sb = b;
  backend::smooth_element_field(s, 3, Sa, scratch);
  backend::smooth_element_field(s, 3, Sb, scratch);
  // Σ V a : S³b = Σ V S³a : b to round-off, while either differs from Σ V a : b at order one.
  EXPECT_NEAR(inner(s, a, Sb), inner(s, Sa, b), 1e-12 * inner(s, a, a));
  EXPECT_GT(std::abs(inner(s, a, Sb) - inner(s, a, b)), 1e-3 * inner(s, a, a));
  // Eigenvalues in [0, 1]: no field grows, and a random one loses most of its scatter.
  EXPECT_LT(inner(s, Sa, Sa), 0.5 * inner(s, a, a));
  std::vector<Mat3> uniform(n, a[0]);
  backend::smooth_element_field(s, 3, uniform, scratch);
  for (const Mat3& u : uniform) EXPECT_LT((u - a[0]).norm(), 1e-13 * a[0].norm());
}

TEST(SlipStage, WorkOfSmoothedSlipIsTheEnergyTheBondsGiveUp) {
  // One step of slip on a disordered lattice of central springs: Σ τ Δγ V (the plastic work) equals
  // the bonds' elastic energy released by carrying their references, to first order in the slip
  // (here about 1e-3 of the elastic strains), with and without smoothing. (Shear springs add the
  // work of the force stress's skew part on the plastic spin, which the resolved stress, the
  // symmetric part's, does not see.) Smoothing the driving stress without the carrying, or the other
  // way round, breaks it at the order of the stresses' scatter.
  for (int passes : {0, 3}) {
    std::mt19937 rng(11);
    System s = disordered_slip_lattice(rng, 0.0);
    s.model.plasticity.smoothing_passes = passes;
    s.model.plasticity.law.rate_exponent = 5;
    s.model.plasticity.law.reference_rate = 1.0;
    for (auto& xi : s.slip_state.crss) xi.setConstant(1e-3);
    s.dt = 1e-8;
    const double before = backend::bond_energy(s);
    backend::slip_stage(s);
    backend::evaluate_bonds(s);
    const double released = before - backend::bond_energy(s), work = backend::plastic_work(s);
    ASSERT_GT(work, 0.0);
    EXPECT_NEAR(released, work, 2e-3 * work) << passes << " passes";
  }
}

TEST(SlipStage, BondsModelHasNoSlipState) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
  backend::setup_slip(s);
  EXPECT_EQ(s.slip_state.size(), 0u);
  const Bonds before = s.bonds;
  backend::slip_stage(s);
  EXPECT_EQ(s.bonds.rest_length, before.rest_length);
}

}  // namespace
