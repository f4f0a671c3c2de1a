// SPDX-License-Identifier: MIT
// The many-body term through the time step (docs/derivations.md §2.3, §8 T2, T3): elastic constants from the
// probe, a rotated grain, momentum and energy conservation, damaged elements, thread independence.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/bonds/events.hpp"
#include "demcp/bonds/failure.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"

using namespace demcp;

namespace {

// FCC, a = 1, central NN springs k (bond bending and twisting off), the given many-body term.
System fcc_with_manybody(int cells, double k, const ManyBodyModel& mb) {
  System s = fixtures::periodic_lattice(LatticeType::fcc, cells);
  fixtures::set_force_stiffness(s, k, 0.0);
  s.model.bond.moment_factor = 0.0;
  s.model.manybody = mb;
  backend::refresh_manybody(s);
  return s;
}

ManyBodyModel copper_model_C() {
  ManyBodyModel mb;
  mb.type = ManyBodyType::local_strain;
  mb.dC11 = 17.6;
  mb.dC12 = 46.0;
  mb.dC44 = 0.0;
  return mb;
}

void expect_stiffness(const Mat6& measured, const Mat6& expected) {
  const double scale = 1e-6 * expected.cwiseAbs().maxCoeff();
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(measured(r, c), expected(r, c), scale) << "C(" << r << "," << c << ")";
}

Mat6 probe(const System& s) {
  ProbeSettings ps;
  ps.strain = 1e-5;
  return measure_stiffness(s, ps).C;
}

void perturb_positions(System& s, double amplitude, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Vec3& p : s.elements.x) p += Vec3(u(rng), u(rng), u(rng));
}

double total_energy(const System& s) {
  return backend::kinetic_energy(s) + backend::bond_energy(s) + backend::manybody_energy(s);
}

// Largest |E(t) − E(0)| of an undamped run of the given duration.
double energy_drift(System s, double dt, double duration) {
  s.dt = dt;
  evaluate_forces(s, false);
  const double e0 = total_energy(s);
  double worst = 0;
  const auto steps = static_cast<int>(std::lround(duration / dt));
  for (int n = 0; n < steps; ++n) {
    step(s, false);
    worst = std::max(worst, std::abs(total_energy(s) - e0));
  }
  return worst;
}

}  // namespace

TEST(ManyBodyPipeline, T2_VolumetricTermAddsKvToC11AndC12) {
  const double K_v = 0.7;
  ManyBodyModel mb;
  mb.type = ManyBodyType::volumetric;
  mb.K_v = K_v;
  const System s = fcc_with_manybody(4, 1.0, mb);
  EXPECT_NEAR(s.manybody.omega[0], 0.25, 1e-14);  // a³/4, to round-off
  expect_stiffness(probe(s), cubic_voigt(2.0 + K_v, 1.0 + K_v, 1.0));
}

TEST(ManyBodyPipeline, T3_CopperModelC) {
  const System s = fcc_with_manybody(4, 75.4, copper_model_C());
  expect_stiffness(probe(s), cubic_voigt(168.4, 121.4, 75.4));
}

TEST(ManyBodyPipeline, RotatedGrainGivesTheRotatedTarget) {
  // Lattice and ΔC both in the grain's frame: the whole stiffness is the target rotated by gᵀ.
  const Mat3 g = sample_to_crystal(random_orientation(7, 0));
  const Mat3 R = g.transpose();
  // The bonds of the cubic cell stay the same pairs and images under a rigid rotation of everything.
  System s = fixtures::periodic_lattice(LatticeType::fcc, 4);
  for (Vec3& p : s.elements.x) p = R * p;
  s.elements.x_ref = s.elements.x;
  s.cell.H = R * s.cell.H;
  for (Vec3& l : s.bonds.branch_prev) l = R * l;
  for (Vec3& l : s.bonds.ref_branch) l = R * l;
  fixtures::set_force_stiffness(s, 75.4, 0.0);
  s.model.bond.moment_factor = 0.0;
  s.model.grain_g = {g};
  s.model.manybody = copper_model_C();
  backend::refresh_manybody(s);
  expect_stiffness(probe(s), rotate_voigt_stiffness(cubic_voigt(168.4, 121.4, 75.4), R));
}

TEST(ManyBodyPipeline, TotalForceVanishesOnAPerturbedLattice) {
  System s = fcc_with_manybody(4, 75.4, copper_model_C());
  s.model.damping.local = 0.0;
  perturb_positions(s, 0.02, 3);
  evaluate_forces(s, false);
  Vec3 total = Vec3::Zero();
  double magnitude = 0, manybody_magnitude = 0;
  for (const Vec3& f : s.elements.force) {
    total += f;
    magnitude += f.norm();
  }
  for (const Vec3& f : s.manybody.f) manybody_magnitude += f.norm();
  ASSERT_GT(manybody_magnitude, 0.01 * magnitude);  // the term is really acting
  EXPECT_LT(total.norm(), 1e-13 * magnitude);
}

TEST(ManyBodyPipeline, UndampedRunConservesEnergyToSecondOrder) {
  System s = fcc_with_manybody(3, 75.4, copper_model_C());
  s.model.damping.local = 0.0;
  s.model.bond.rules.break_in_tension = s.model.bond.rules.break_in_shear = false;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> nd(0.0, 1e-3);
  for (Vec3& v : s.elements.v) v = Vec3(nd(rng), nd(rng), nd(rng));
  // Highest angular frequency √603.2 ≈ 24.6 (docs/derivations.md §2.3): dt = 0.02 is ω·dt ≈ 0.5.
  const double duration = 0.02 * 5000;
  const double coarse = energy_drift(s, 0.02, duration);
  const double fine = energy_drift(s, 0.01, duration);
  System check = s;
  check.dt = 0.02;
  evaluate_forces(check, false);
  const double kinetic0 = backend::kinetic_energy(check);
  for (int n = 0; n < 5000; ++n) step(check, false);
  EXPECT_LT(total_energy(check), 2.0 * kinetic0);  // no blow-up: the energy is about the initial one
  EXPECT_LT(coarse, 0.05 * kinetic0);
  const double ratio = coarse / fine;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

TEST(ManyBodyPipeline, DamagedElementGivesNoNaNAndNoForce) {
  System s = fcc_with_manybody(4, 75.4, copper_model_C());
  s.model.bond.reform = false;
  perturb_positions(s, 0.02, 5);
  // Element 0 keeps two bonds (its term switches off); every bond of its first neighbour fails.
  const BondAdjacency& adj = s.adjacency;
  const std::uint32_t first = adj.offset[0], last = adj.offset[1];
  const std::uint32_t b0 = adj.entries[first] >> 1;
  const std::uint32_t isolated = s.bonds.i[b0] == 0 ? s.bonds.j[b0] : s.bonds.i[b0];
  std::vector<std::uint32_t> failing;
  for (std::uint32_t k = first + 2; k < last; ++k) failing.push_back(adj.entries[k] >> 1);
  for (std::uint32_t k = adj.offset[isolated]; k < adj.offset[isolated + 1]; ++k)
    failing.push_back(adj.entries[k] >> 1);
  std::sort(failing.begin(), failing.end());
  failing.erase(std::unique(failing.begin(), failing.end()), failing.end());
  for (std::uint32_t b : failing) s.bonds.failing[b] = static_cast<std::uint8_t>(FailureMode::tension);
  s.bond_events.flagged = failing;
  apply_bond_events(s);
  evaluate_forces(s, false);
  EXPECT_FALSE(s.manybody.pre[0].valid);
  for (std::uint32_t k = first; k < last; ++k) EXPECT_EQ(s.manybody.f[k], Vec3::Zero());
  EXPECT_EQ(s.elements.force[isolated], Vec3::Zero());
  for (std::size_t e = 0; e < s.elements.size(); ++e) ASSERT_TRUE(s.elements.force[e].allFinite()) << e;
  EXPECT_TRUE(std::isfinite(backend::manybody_energy(s)));
}

TEST(ManyBodyPipeline, OneAndTwoThreadsGiveTheSameBits) {
  System s = fcc_with_manybody(11, 75.4, copper_model_C());
  ASSERT_EQ(s.elements.size(), 5324u);
  perturb_positions(s, 0.02, 9);
  System two = s;
  const int threads = demcp::threads::current_threads();
  demcp::threads::configure_threads(1);
  evaluate_forces(s, false);
  demcp::threads::configure_threads(2);
  evaluate_forces(two, false);
  demcp::threads::configure_threads(threads);
  for (std::size_t e = 0; e < s.elements.size(); ++e) ASSERT_EQ(s.elements.force[e], two.elements.force[e]) << e;
}
