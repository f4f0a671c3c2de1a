// SPDX-License-Identifier: MIT
// Velocity Verlet, local damping and the time-step estimate against docs/derivations.md §8 T7, T8, T14.
#include <gtest/gtest.h>

#include <random>

#include "../../support/systems.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/dynamics/step.hpp"

using namespace demcp;

namespace {
// Element 0 held fixed (a grip at zero velocity), element 1 free on a bond of k_n = 1, m = 1.
System oscillator(double alpha, double dt) {
  System s = fixtures::bonded_pair(0.5);
  fixtures::set_force_stiffness(s, 1.0, 1.0);
  s.model.bond.moment_factor = 0;
  s.model.damping.local = alpha;
  s.elements.motion[0] = Motion::grip_bottom;
  s.dt = dt;
  s.elements.x[1].x() += 1.0;  // x0 = 1, v0 = 0
  evaluate_forces(s, false);
  return s;
}

// Periodic chain of n unit masses and unit springs along x (T7).
System chain(int n, double dt) {
  System s;
  s.cell.periodic = true;
  s.cell.H = Vec3(n, 100, 100).asDiagonal();
  s.elements.resize(static_cast<std::size_t>(n));
  std::mt19937_64 rng(0);
  std::normal_distribution<double> noise(0.0, 1e-3);
  for (int k = 0; k < n; ++k) {
    s.elements.x[static_cast<std::size_t>(k)] = Vec3(k + 0.5 + noise(rng), 50, 50);
    s.elements.radius[static_cast<std::size_t>(k)] = 0.5;
  }
  fixtures::set_unit_masses(s);
  s.model.bond.radius_multiplier = 1.0;
  s.model.bond.moment_factor = 0;
  s.model.damping.local = 0;
  for (int k = 0; k + 1 < n; ++k) add_bond(s, static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k + 1), {0, 0, 0});
  add_bond(s, 0, static_cast<std::uint32_t>(n - 1), {-1, 0, 0});
  build_adjacency(s);
  fixtures::set_force_stiffness(s, 1.0, 0.0);
  // Rest length = lattice spacing 1 (the noise is the initial perturbation).
  for (auto& l : s.bonds.rest_length) l = 1.0;
  s.dt = dt;
  evaluate_forces(s, false);
  return s;
}

double max_displacement(const System& s) {
  double u = 0;
  for (std::size_t k = 0; k < s.elements.size(); ++k)
    u = std::max(u, std::abs(s.elements.x[k].x() - (static_cast<double>(k) + 0.5)));
  return u;
}

double oscillator_energy(const System& s) { return backend::kinetic_energy(s) - 0.5 * s.elements.omega[1].squaredNorm() / s.elements.inv_inertia[1] + backend::bond_energy(s); }
}  // namespace

TEST(Integrator, T14_LocalDampingEnergyLossPerPeriod) {
  // A leapfrog oscillator (m = k = 1, x0 = 1, dt = 1e-4) loses these fractions in one
  // natural period; our velocity Verlet with the damped force is the same scheme, so they agree to O(dt).
  const std::pair<double, double> cases[] = {{0.01, 0.039212}, {0.05, 0.181404}, {0.7, 0.931746}};
  for (const auto& [alpha, loss] : cases) {
    System s = oscillator(alpha, 1e-4);
    const double e0 = oscillator_energy(s);
    const int steps = static_cast<int>(std::ceil(2 * M_PI / 1e-4));
    for (int k = 0; k < steps; ++k) step(s, false);
    EXPECT_NEAR(1.0 - oscillator_energy(s) / e0, loss, 2e-4) << "alpha " << alpha;
  }
}

TEST(Integrator, T7_ChainStableAtCriticalStepUnstableJustAbove) {
  {
    System s = chain(64, 1.00);
    bool bounded = true;
    for (int k = 0; k < 20000 && bounded; ++k) {
      step(s, false);
      bounded = max_displacement(s) < 1e3;
    }
    EXPECT_TRUE(bounded);
  }
  {
    System s = chain(64, 1.01);
    int blow_up = -1;
    for (int k = 0; k < 20000 && blow_up < 0; ++k) {
      step(s, false);
      if (max_displacement(s) > 1e3) blow_up = k;
    }
    EXPECT_GE(blow_up, 0);
    EXPECT_LT(blow_up, 2000);
  }
}

TEST(Integrator, T8_CriticalStepEstimateOfBondedFcc) {
  // Touching unit-mass spheres, NN bonds only: Δt_c = 0.70711 √(m/k_n) for k_s = 0 and 0.31623 for
  // k_s = k_n (exact 2/ω_max; the per-element estimate times √2 reproduces it, docs/derivations.md §6).
  System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
  s.model.bond.moment_factor = 0;
  fixtures::set_force_stiffness(s, 1.0, 0.0);
  EXPECT_NEAR(critical_timestep(s), 0.70711, 1e-5);
  fixtures::set_force_stiffness(s, 1.0, 1.0);
  EXPECT_NEAR(critical_timestep(s), 0.31623, 1e-5);
}

TEST(Integrator, EnergyConservedToSecondOrderWithoutDamping) {
  // Random small velocities on a periodic FCC crystal with all four springs; no damping. The energy
  // error of velocity Verlet is O(dt²): halving dt must cut it by about 4.
  auto run = [](double fraction) {
    System s = fixtures::periodic_lattice(LatticeType::fcc, 3);
    fixtures::set_force_stiffness(s, 1.0, 0.4);
    s.model.damping.local = 0;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1e-3);
    for (auto& v : s.elements.v) v = Vec3(g(rng), g(rng), g(rng));
    for (auto& w : s.elements.omega) w = Vec3(g(rng), g(rng), g(rng)) * 3;
    s.dt = fraction * critical_timestep(s);
    evaluate_forces(s, false);
    const double e0 = backend::kinetic_energy(s) + backend::bond_energy(s);
    double worst = 0;
    const double duration = 200 * critical_timestep(s);
    while (s.time < duration) {
      step(s, false);
      worst = std::max(worst, std::abs(backend::kinetic_energy(s) + backend::bond_energy(s) - e0) / e0);
    }
    return worst;
  };
  const double coarse = run(0.2), fine = run(0.1);
  EXPECT_LT(coarse, 2e-2);
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_LT(coarse / fine, 5.0);
}
