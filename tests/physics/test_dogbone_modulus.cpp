// SPDX-License-Identifier: MIT
// The dog-bone's Young's modulus against the periodic probe of the same packing and bond parameters
// (E = 9KG/(3K+G) from the isotropic projections of the measured C).
// - A slow run: its initial slope equals the quasi-static limit of the same test (static_tensile_reading:
//   the same grips, extensometer and grip reaction over the nominal gauge area, at static equilibrium),
//   and the Love–Weber stress of the gauge's core gives the probe's E within 10 %.
// - The whole specimen (grip reaction over the nominal area) is softer by its under-bonded skin:
//   elements are kept by their centres, so the surface layer misses the bonds to the elements carved
//   away. In the quasi-static limit the skin's effect falls as the gauge widens, and from 16 mean
//   diameters across the gauge the whole dog-bone's E is within 10 % of the probe's.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/loading/linear_response.hpp"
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

// The probe on a cube of the same packing. Cells of 850 elements come out 8 % stiffer (periodic images
// constrain the non-affine relaxation); 2 850 and 6 800 elements agree within 1 %.
double probe_youngs_modulus() {
  Assembly cell = build_assembly(default_config(with({"specimen.shape=periodic", "specimen.size=[3.6e-3,3.6e-3,3.6e-3]"})));
  ProbeSettings ps;
  ps.relax_tolerance = 1e-8;
  ps.max_iterations = 30000;
  const StiffnessMeasurement m = measure_stiffness(cell.system, ps);
  EXPECT_LT(m.worst_residual, ps.relax_tolerance);
  const Isotropic iso = isotropic_projection(m.C);
  return 9 * iso.K * iso.G / (3 * iso.K + iso.G);
}

// The whole dog-bone's quasi-static E (grip reaction over the nominal gauge area, extensometer strain).
double static_youngs_modulus(const Assembly& a, const TensileRig& rig) {
  StaticSettings settings;
  settings.max_iterations = 40000;
  const TensileReading r = static_tensile_reading(a.system, rig, 1e-5, settings);
  return r.stress / r.strain;
}
}  // namespace

TEST(DogboneModulus, SlowRunIsQuasiStaticAndItsGaugeCoreMatchesTheProbe) {
  const double E_probe = probe_youngs_modulus();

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
  const double E_static = static_youngs_modulus(a, rig);  // before the run changes the state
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
  std::cout << "elements " << s.elements.size() << ", probe E " << E_probe / 1e9 << " GPa, gauge core E "
            << E_core / 1e9 << " GPa, whole dog-bone E " << E_run / 1e9 << " GPa (quasi-static limit "
            << E_static / 1e9 << " GPa)\n";
  EXPECT_NEAR(E_core / E_probe, 1.0, 0.10);
  // Quasi-static (docs/model.md §6): the slope within 1 % of its rate-independent limit, the accuracy the
  // time-to-solution check asks of a curve when the rate is halved.
  EXPECT_NEAR(E_run / E_static, 1.0, 0.01);
}

TEST(DogboneModulus, WholeSpecimenReachesTheProbeAsTheGaugeWidens) {
  const double E_probe = probe_youngs_modulus();
  double mean_diameter = 0, previous = 0;
  for (const double gauge : {2.5e-3, 3.5e-3, 4.2e-3}) {
    Assembly a = build_assembly(default_config(with({fmt::format("specimen.gauge_diameter={}", gauge)})));
    System& s = a.system;
    mean_diameter = 0;
    for (double r : s.elements.radius) mean_diameter += 2 * r / static_cast<double>(s.elements.size());
    const TensileRig rig = setup_tensile(s, a.geometry, 0.0, 0.5 * a.geometry.grip_length);
    evaluate_forces(s, false);
    const double ratio = static_youngs_modulus(a, rig) / E_probe;
    // The skin as a layer δ that carries nothing: (1 − 2δ/D)² = E/E_probe.
    const double skin = 0.5 * gauge * (1.0 - std::sqrt(ratio));
    std::cout << "gauge " << gauge / mean_diameter << " mean diameters across, " << s.elements.size()
              << " elements: E/E_probe " << ratio << ", skin " << skin / mean_diameter << " mean diameters\n";
    EXPECT_GT(ratio, previous);  // the skin's share falls as the gauge widens
    EXPECT_LT(ratio, 1.0);
    // Kept by their centres, the surface elements miss at most the bonds of half their own depth.
    EXPECT_LT(skin, 0.5 * mean_diameter);
    previous = ratio;
  }
  EXPECT_GT(previous, 0.90) << "at 16 mean diameters across the gauge";
}
