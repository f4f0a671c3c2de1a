// SPDX-License-Identifier: MIT
// A small dog-bone pulled slowly against the periodic probe of the same packing and bond parameters
// (E = 9KG/(3K+G) from the isotropic projections of the measured C). The axial Love–Weber stress of the
// gauge's core over the extensometer strain must give that E within 10 %. The whole specimen's E (grip
// force over the nominal area) is lower by the under-bonded surface skin (THEORY.md §2.2 caveat); at
// this size (9 elements across the gauge) the test asserts only that it is softer and by how much it
// may be at most: the skin of one element diameter holds about 2 d̄/R = 40 % of the bonds' share of
// the area at half stiffness, i.e. up to 20–25 % softer.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/assembly.hpp"

using namespace demcp;

namespace {
const std::vector<std::string> material = {"packing.radius_min=1.0e-4", "packing.radius_max=1.66e-4",
                                           "bonds.break_in_tension=false", "bonds.break_in_shear=false"};
std::vector<std::string> with(std::vector<std::string> extra) {
  extra.insert(extra.begin(), material.begin(), material.end());
  return extra;
}
}  // namespace

TEST(DogboneModulus, MatchesPeriodicProbeWithinTenPercent) {
  // The periodic probe on a cube of the same packing. Cells of 850 elements come out 8 % stiffer
  // (periodic images constrain the non-affine relaxation); 2 850 and 6 800 elements agree within 1 %.
  Assembly cell = build_assembly(default_config(with({"specimen.shape=periodic", "specimen.size=[3.6e-3,3.6e-3,3.6e-3]"})));
  ProbeSettings ps;
  ps.relax_tolerance = 1e-6;
  ps.max_iterations = 30000;
  const StiffnessMeasurement m = measure_stiffness(cell.system, ps);
  const Isotropic iso = isotropic_projection(m.C);
  const double E_probe = 9 * iso.K * iso.G / (3 * iso.K + iso.G);

  // The dog-bone, pulled slowly enough for about 20 wave transits in the elastic range.
  Assembly a = build_assembly(default_config(with({"specimen.gauge_diameter=2.5e-3"})));
  System& s = a.system;
  double r_max = 0;
  for (double r : s.elements.radius) r_max = std::max(r_max, r);
  const double c = std::sqrt(s.model.bond.modulus / s.model.density);
  const double L = a.geometry.total_length();
  const double velocity = 2e-5 * c;
  const TensileRig rig = setup_tensile(s, a.geometry, velocity, 0.5 * a.geometry.grip_length, 3 * L / c);
  evaluate_forces(s, false);
  std::vector<double> strain, stress, core_stress;
  const double core_radius = 0.5 * a.geometry.gauge_diameter - 3 * r_max;
  const double core_half_length = 0.3 * a.geometry.gauge_length;
  const double core_volume = M_PI * core_radius * core_radius * 2 * core_half_length;
  auto core_axial_stress = [&]() {
    double sum = 0;
    for (std::uint32_t b = 0; b < s.bonds.size(); ++b) {
      const Vec3 mid = 0.5 * (s.elements.x[s.bonds.i[b]] + s.elements.x[s.bonds.j[b]]);
      if (std::hypot(mid.x(), mid.y()) < core_radius && std::abs(mid.z()) < core_half_length)
        sum -= s.bonds.force_j[b].z() * s.bonds.branch_prev[b].z();
    }
    return sum / core_volume;
  };
  while (s.time < 3 * L / c + 8e-4 * L / (2 * velocity)) {
    drive_grips(s, rig);
    const bool measure = s.step % 50 == 0;
    step(s, measure);
    if (measure && s.time > 3 * L / c) {
      const TensileReading r = read_tensile(s, rig);
      strain.push_back(r.strain);
      stress.push_back(r.stress);
      core_stress.push_back(core_axial_stress());
    }
  }
  // Slope over the steady part of the loading (after the ramp).
  const double E_run = youngs_modulus(strain, stress, 1.0);
  const double E_core = youngs_modulus(strain, core_stress, 1.0);
  std::cout << "probe relaxation: up to " << m.max_iterations_used << " iterations, residual " << m.worst_residual
            << ", unrelaxed E share " << m.C_unrelaxed(2, 2) / m.C(2, 2) << "\n";
  std::cout << "elements " << s.elements.size() << ", probe E " << E_probe / 1e9 << " GPa (K " << iso.K / 1e9
            << ", G " << iso.G / 1e9 << "), gauge core E " << E_core / 1e9 << " GPa, whole dog-bone E "
            << E_run / 1e9 << " GPa\n";
  EXPECT_NEAR(E_core / E_probe, 1.0, 0.10);
  EXPECT_LT(E_run, E_probe);
  EXPECT_GT(E_run / E_probe, 0.70);
}
