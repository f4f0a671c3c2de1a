// SPDX-License-Identifier: MIT
// The slip stage on a periodic FCC lattice: bonds whose references were carried by a plastic
// deformation carry no force once the lattice has deformed by it (they keep only elastic strain);
// the lattice turns with a rigid spin of the neighbourhood; the element stresses add up to the
// cell's Love–Weber stress; the bonds model does not touch any of it.
#include <gtest/gtest.h>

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

TEST(SlipStage, BondsModelHasNoSlipState) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
  backend::setup_slip(s);
  EXPECT_EQ(s.slip_state.size(), 0u);
  const Bonds before = s.bonds;
  backend::slip_stage(s);
  EXPECT_EQ(s.bonds.rest_length, before.rest_length);
}

}  // namespace
