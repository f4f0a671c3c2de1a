// SPDX-License-Identifier: MIT
// The many-body term follows re-formed and rewired bonds (docs/model.md §4): a bond (re)formed or created
// takes its current branch, with the neighbourhood's rotation taken out, as the term's reference. So
// under any homogeneous deformation F = R U an assembly whose bonds all re-formed is strain-free for the
// term (E_i = ½(RᵀR − I) = 0), a bond rewired then adds no strain, and re-forming one bond of a rigidly
// rotated assembly leaves it strain-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "../../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/bonds/events.hpp"
#include "demcp/bonds/failure.hpp"
#include "demcp/bonds/rewiring.hpp"

using namespace demcp;

namespace {

// FCC cell of 4³ unit cells (256 elements, 12 bonds each) with a cubic ΔC, reference = assembly.
System lattice() {
  System s = fixtures::periodic_lattice(LatticeType::fcc, 4);
  fixtures::set_force_stiffness(s, 1.0, 0.5);
  s.model.manybody.type = ManyBodyType::local_strain;
  s.model.manybody.dC11 = 3.0;
  s.model.manybody.dC12 = 2.0;
  s.model.manybody.dC44 = 1.0;
  s.model.bond.reform = true;
  s.model.bond.reform_limit = 10.0;  // every failure re-forms
  backend::refresh_manybody(s);
  return s;
}

void deform(System& s, const Mat3& F, const Vec3& shift = Vec3::Zero()) {
  for (Vec3& x : s.elements.x) x = F * x + shift;
  s.cell.H = F * s.cell.H;
}

// A rotation by 0.3 rad about a tilted axis, and a stretch of about 1 %.
Mat3 rotation() { return Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix(); }
Mat3 stretch() {
  Mat3 E;
  E << 0.010, 0.003, -0.002, 0.003, -0.004, 0.005, -0.002, 0.005, 0.007;
  return Mat3::Identity() + E;
}

// Largest pair force of the term over the bonds, after evaluating it at the current positions.
double largest_term_force(System& s) {
  backend::evaluate_manybody(s);
  double largest = 0;
  for (std::uint32_t b = 0; b < s.bonds.size(); ++b) largest = std::max(largest, backend::manybody_pair_force(s, b).norm());
  return largest;
}

// The bonds fail in shear and re-form, as one step's events (in id order).
void reform(System& s, std::vector<std::uint32_t> bonds) {
  for (std::uint32_t b : bonds) s.bonds.failing[b] = static_cast<std::uint8_t>(FailureMode::shear);
  s.bond_events.flagged = std::move(bonds);
  apply_bond_events(s);
}

std::vector<std::uint32_t> all_bonds(const System& s) {
  std::vector<std::uint32_t> ids(s.bonds.size());
  std::iota(ids.begin(), ids.end(), 0u);
  return ids;
}

}  // namespace

TEST(ManyBodyReference, EveryBondReformedUnderHomogeneousDeformationCarriesNoTermForce) {
  System s = lattice();
  deform(s, rotation() * stretch(), Vec3(0.1, -0.2, 0.3));
  const double strained = largest_term_force(s);
  ASSERT_GT(strained, 1e-3);  // ΔC ~ 1 Pa on strains of 1e-2 and unit lengths
  const double energy = backend::manybody_energy(s);
  reform(s, all_bonds(s));
  ASSERT_EQ(s.counters.reformed, s.bonds.size());
  // Round-off of E = ½(RᵀR − I) ~ 1e-16 against strains of 1e-2.
  EXPECT_LT(largest_term_force(s), 1e-12 * strained);
  EXPECT_LT(backend::manybody_energy(s), 1e-20 * energy);
}

TEST(ManyBodyReference, RewiredBondCarriesNoTermForceWhereItsNeighbourhoodIsRelaxed) {
  System s = lattice();
  // A second-neighbour pair (one lattice constant apart, unbonded), found before deforming: its image
  // is in cell coordinates, so it holds after.
  const double nn = 2 * s.elements.radius[0];
  PairCandidate pair{};
  for (const PairCandidate& c : find_pairs(s.elements.x, 1.0001, s.cell))
    if ((s.elements.x[c.j] - s.elements.x[c.i] + s.cell.shift(c.image)).norm() > 1.0001 * nn) {
      pair = c;
      break;
    }
  ASSERT_NE(pair.i, pair.j);
  deform(s, rotation() * stretch());
  const double strained = largest_term_force(s);
  reform(s, all_bonds(s));
  s.rewiring.new_pairs = {pair};
  ASSERT_EQ(create_rewired_bonds(s), 1u);
  // Taken from the assembly geometry, its reference would strain both ends by about 1e-2 / 13.
  EXPECT_LT(largest_term_force(s), 1e-12 * strained);
}

TEST(ManyBodyReference, OneBondReformedInARigidlyRotatedAssemblyLeavesItStrainFree) {
  System s = lattice();
  System strained_copy = s;
  deform(strained_copy, stretch());
  const double scale = largest_term_force(strained_copy);
  deform(s, rotation(), Vec3(0.3, 0.1, -0.2));
  const double before = largest_term_force(s);
  EXPECT_LT(before, 1e-12 * scale);  // objective
  reform(s, {17});
  // Were its reference the rotated branch as it stands, the element's fit would mix two frames: a
  // strain of order 0.3 / 13, forces comparable to `scale`.
  EXPECT_LT(largest_term_force(s), 1e-12 * scale);
}

TEST(ManyBodyReference, AReformedBondOfAnIllConditionedNeighbourhoodKeepsItsReference) {
  // Element 0 bonded to three neighbours (each of which has too few bonds for a term of its own): along
  // x, y and (0.6, 0.6, h). At h = 1 the fabric is well conditioned and bond 0 re-forms with the
  // reference Rᵀ l (F = R U homogeneous); at h = 0.02 (condition number about 3 000) it keeps its own,
  // as any mismatch between its reference vectors would be amplified that much.
  for (const double h : {1.0, 0.02}) {
    System s;
    s.elements.resize(4);
    s.elements.x = {Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.6, 0.6, h).normalized()};
    s.elements.x_ref = s.elements.x;
    for (double& r : s.elements.radius) r = 0.5;
    fixtures::set_unit_masses(s);
    for (std::uint32_t j = 1; j < 4; ++j) add_bond(s, 0, j, {0, 0, 0});
    build_adjacency(s);
    s.model.manybody.type = ManyBodyType::volumetric;
    s.model.manybody.K_v = 1.0;
    s.model.bond.reform = true;
    s.model.bond.reform_limit = 10.0;
    backend::refresh_manybody(s);
    const Vec3 assembled = s.bonds.ref_branch[0];
    deform(s, rotation() * stretch());
    largest_term_force(s);
    reform(s, {0});
    if (h == 1.0) {
      EXPECT_LT((s.bonds.ref_branch[0] - rotation().transpose() * s.elements.x[1]).norm(), 1e-12);
    } else {
      EXPECT_EQ(s.bonds.ref_branch[0], assembled);
    }
  }
}
