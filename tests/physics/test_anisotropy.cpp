// SPDX-License-Identifier: MIT
// Anisotropic cubic elasticity through the whole pipeline (configuration -> random periodic packing
// -> direction laws -> elastic probe -> crystal-frame fit): docs/derivations.md §1.2-1.5 (T5), §3
// (polycrystal homogenisation), §4 (probe), and the fit of the pair model to the reference materials.
//
// Noise levels used as tolerances were measured on these packings (seeds 1-3, default radii,
// porosity 0.36) and are stated where they are used: a random packing of N elements is only
// statistically isotropic, so its C carries a fabric error that falls slowly with N.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcp/crystal/orientation.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/util/error.hpp"

using namespace demcp;

namespace {

// Cubic periodic cells of the default radii: 3 mm holds 485 elements, 4 mm 1150, 5.5 mm 2990.
constexpr double kSmallCell = 3e-3;
constexpr double kCell = 4e-3;
constexpr double kLargeCell = 5.5e-3;

Config periodic_config(double edge, const std::vector<std::string>& settings) {
  std::vector<std::string> all{"specimen.shape=periodic", fmt::format("specimen.size=[{0}, {0}, {0}]", edge)};
  all.insert(all.end(), settings.begin(), settings.end());
  return default_config(all);
}

Mat6 crystal_frame(const Mat6& C_sample, const System& s) { return rotate_voigt_stiffness(C_sample, s.model.grain_g[0]); }

// Ctest sets DEMCP_SOURCE_DIR; run by hand, resource_dir() finds the data in the source tree.
void point_at_source_data() {
  const char* source = std::getenv("DEMCP_SOURCE_DIR");
  if (source != nullptr && std::getenv("DEMCP_DATA_DIR") == nullptr)
    setenv("DEMCP_DATA_DIR", (std::string(source) + "/data").c_str(), 0);
}

// Cubic-harmonic normal stiffness, (almost) no shear stiffness: docs/derivations.md §1.5 / §8 T5.
Config cubic_harmonic_config(double edge, double beta) {
  return periodic_config(edge, {"anisotropy.type=cubic_harmonic", fmt::format("anisotropy.normal.beta={}", beta),
                                "bonds.stiffness_ratio=1e6", "grains.orientation=fixed"});
}

double t5_zener(double beta) { return (105.0 - 8.0 * beta) / (105.0 + 12.0 * beta); }

}  // namespace

// T5 on the packing's own bond fabric: the affine Zener ratio of k_n = k0 [1 + beta(sum n^4 - 3/5)]
// is (105 - 8 beta)/(105 + 12 beta), and central bonds obey the Cauchy relation C12 = C44 exactly.
// Fabric noise: with beta = 0 the 2990-element packings give |Z - 1| <= 0.015 (seeds 1-3), the
// tolerance is twice that.
TEST(Anisotropy, T5_AffineZenerOnRandomFabric) {
  for (double beta : {-2.5, 0.0, 3.75}) {
    const Assembly a = build_assembly(cubic_harmonic_config(kLargeCell, beta));
    const CubicFit f = fit_cubic(crystal_frame(bond_network_affine_stiffness(a.system), a.system));
    EXPECT_NEAR(f.zener / t5_zener(beta), 1.0, 0.03) << "beta = " << beta;
    // k_s = k_n / 1e6 leaves C44 - C12 = rho <K_s> / 6 ~ 1e-6 C11 (docs/derivations.md §1.4).
    EXPECT_NEAR(f.C12, f.C44, 1e-5 * f.C11) << "beta = " << beta;
  }
}

// T5 through the probe: relaxation keeps the sign of the anisotropy, lowers C (the non-affine
// correction -Xi^T H^+ Xi is negative semidefinite, docs/derivations.md §1.2) and breaks the Cauchy relation
// in the direction §1.4 states (C44 drops more than C12): the relaxed random packing is NOT at
// C12 = C44. Measured (485 elements): Z = 1.54 and 0.66, (C12 - C44)/C11 = 0.26 and 0.21.
TEST(Anisotropy, T5_RelaxationOnRandomPacking) {
  for (double beta : {-2.5, 3.75}) {
    const Config c = cubic_harmonic_config(kSmallCell, beta);
    const Assembly a = build_assembly(c);
    const ElasticReport r = measure_elastic(a.system, probe_settings(c));
    const Mat6 affine = bond_network_affine_stiffness(a.system);
    // The probe's unrelaxed stress is the affine sum (central differences leave O(h^2) = 1e-10).
    EXPECT_LT((r.C_unrelaxed - affine).norm(), 1e-6 * affine.norm());
    EXPECT_LT(r.relax_residual, c.get_real("elastic.relax_tolerance"));
    EXPECT_LT(r.asymmetry, 1e-6);  // energy-based model, docs/derivations.md §4 step 6
    // Fabric noise on Z is 0.03 (the isotropic case, test above at 2990 elements; 0.025 at 485).
    if (beta < 0)
      EXPECT_GT(r.crystal.zener, 1.03);
    else
      EXPECT_LT(r.crystal.zener, 0.97);
    const Eigen::SelfAdjointEigenSolver<Mat6> drop(affine - r.C_sample);
    EXPECT_GT(drop.eigenvalues().minCoeff(), 0.0) << "relaxation must lower every stiffness mode";
    // Cauchy relation pair by pair (eq. 1.3): C_iijj = C_ijij for the affine part, C_iijj > C_ijij relaxed.
    const Mat6 A = crystal_frame(affine, a.system), C = crystal_frame(r.C_sample, a.system);
    constexpr std::array<std::array<int, 3>, 3> pairs{{{1, 2, 3}, {0, 2, 4}, {0, 1, 5}}};  // (i, j, Voigt of ij)
    for (const auto& [i, j, shear] : pairs) {
      EXPECT_NEAR(A(i, j), A(shear, shear), 1e-5 * A(0, 0));
      EXPECT_GT(C(i, j), C(shear, shear)) << "beta = " << beta << ", pair " << shear;
    }
  }
}

// Rotating the crystal rotates its C (docs/model.md §4: the laws act on n_crystal = g n_sample). Noise:
// the same model on independent 485-element packings differs by ||dC||/||C|| = 0.08-0.15 (seeds 1-3),
// the tolerance is 0.10 (0.07 measured here); the wrong rotation direction (g instead of g^T) misses
// by 0.27.
TEST(Anisotropy, SingleCrystalRotationInvariance) {
  const PairModel model = pair_family(AxisSet::u111, 4.0, 200e9, 2.5);
  const Config fixed = with_pair_model(periodic_config(kSmallCell, {"grains.orientation=fixed"}), model);
  const Config random = with_pair_model(periodic_config(kSmallCell, {"grains.orientation=random"}), model);
  const ElasticReport r0 = elastic_report(fixed);
  const ElasticReport rg = elastic_report(random);
  const Mat3 g = sample_to_crystal(random_orientation(static_cast<std::uint64_t>(random.get_int("seed")), 0));
  const double scale = r0.C_sample.norm();
  // A crystal-frame C goes to the sample frame with R = g^T.
  const double error = (rg.C_sample - rotate_voigt_stiffness(r0.C_sample, g.transpose())).norm() / scale;
  const double wrong = (rg.C_sample - rotate_voigt_stiffness(r0.C_sample, g)).norm() / scale;
  EXPECT_LT(error, 0.10);
  EXPECT_GT(wrong, 0.20);
  // elastic_report rotates into the crystal frame with g: the rotated crystal reads as the same cubic crystal.
  EXPECT_NEAR(rg.crystal.zener, r0.crystal.zener, 0.10 * r0.crystal.zener);
  EXPECT_NEAR(rg.crystal.C44, r0.crystal.C44, 0.10 * r0.crystal.C44);
  EXPECT_LT(rg.crystal.residual, 0.05);            // 0.02-0.04 measured for the unrotated crystals
  EXPECT_GT(fit_cubic(rg.C_sample).residual, 0.1);  // the same C read in the sample frame is not cubic
  // stiffness.json carries the same numbers (its documented keys; doubles round-trip exactly).
  const nlohmann::json j = nlohmann::json::parse(stiffness_json(rg));
  EXPECT_EQ(j["C_voigt_Pa"][4][2].get<double>(), rg.C_sample(4, 2));
  EXPECT_EQ(j["C11_Pa"].get<double>(), rg.crystal.C11);
  EXPECT_EQ(j["C12_Pa"].get<double>(), rg.crystal.C12);
  EXPECT_EQ(j["C44_Pa"].get<double>(), rg.crystal.C44);
  EXPECT_EQ(j["zener"].get<double>(), rg.crystal.zener);
  EXPECT_EQ(j["cubic_residual"].get<double>(), rg.crystal.residual);
  EXPECT_EQ(j["asymmetry"].get<double>(), rg.asymmetry);
  EXPECT_EQ(j["K_Pa"].get<double>(), rg.iso.K);
  EXPECT_EQ(j["G_Pa"].get<double>(), rg.iso.G);
}

// Polycrystal of 100 random grains vs the single crystal of the same model on the same packing
// (docs/derivations.md §3). Affine limit (exact): C is linear in the bond stiffnesses and a boundary bond
// takes the mean of both grains' values, so the polycrystal is the orientation average of the single
// crystal: K equal, G = Voigt G of the crystal. Relaxed: K equal and G >= HS-, G below its own affine
// value. Fabric noise on K and G between packings is 0.03 (1150 elements, seeds 1-2).
// Grains of ~12 elements relax less than the single crystal (boundary bonds average the anisotropy
// away), so the relaxed G sits ~2 % above HS+ for this model (HS+ and HS- are 0.2 % apart): the HS
// window itself needs grains much larger than the non-affine relaxation length.
TEST(Anisotropy, PolycrystalHomogenisation) {
  const PairModel model = pair_family(AxisSet::u111, 2.0, 200e9, 2.5);
  const Config single = with_pair_model(periodic_config(kCell, {"grains.count=1"}), model);
  const Config poly = with_pair_model(periodic_config(kCell, {"grains.count=100"}), model);
  const ElasticReport rs = elastic_report(single);
  const ElasticReport rp = elastic_report(poly);
  constexpr double noise = 0.03;

  const Mat3 g0 = sample_to_crystal(random_orientation(static_cast<std::uint64_t>(single.get_int("seed")), 0));
  const CubicFit affine_crystal = fit_cubic(rotate_voigt_stiffness(rs.C_unrelaxed, g0));
  const CubicBounds affine_bounds =
      cubic_polycrystal_bounds(affine_crystal.C11, affine_crystal.C12, affine_crystal.C44);
  const Isotropic affine_poly = isotropic_projection(rp.C_unrelaxed);
  EXPECT_NEAR(affine_poly.K / affine_bounds.K, 1.0, noise);
  EXPECT_NEAR(affine_poly.G / affine_bounds.G_voigt, 1.0, noise);

  const CubicBounds bounds = cubic_polycrystal_bounds(rs.crystal.C11, rs.crystal.C12, rs.crystal.C44);
  EXPECT_NEAR(rp.iso.K / bounds.K, 1.0, noise);
  EXPECT_GT(rp.iso.G, bounds.G_hs_lower * (1.0 - noise));
  EXPECT_LT(rp.iso.G, affine_poly.G);
  // The polycrystal is isotropic: its cubic fit has Zener ratio 1 within the fabric noise.
  EXPECT_NEAR(rp.crystal.zener, 1.0, noise);
  RecordProperty("poly_G_over_HS_upper", fmt::format("{:.4f}", rp.iso.G / bounds.G_hs_upper));
}

// The Hashin–Shtrikman window (docs/derivations.md §3) at a grain size the pair model can relax in: 100
// random grains of about 270 elements each (a 27 000-element cell) against the single crystal of the same
// model on the same packing. Packing noise at this cell, seeds 1-3: 0.43 % (1 sigma) on K and on G_HS+
// of the single crystal; K of the polycrystal minus K of the single crystal +0.14, +0.08, +0.03 %, G
// of the polycrystal +0.15, -0.01, +0.11 % beyond G_HS+ (this model's window is 0.12 % wide).
// With grains.boundary_bonds = contact_grain every bond keeps one crystal's full anisotropy; the mean
// rule of docs/model.md §4 makes boundary bonds less anisotropic, so the packing relaxes less there and the
// polycrystal comes out stiffer than the bounds (K +0.8 %, G 0.8 % above G_HS+ on seed 1).
TEST(Anisotropy, PolycrystalInsideHashinShtrikmanBounds) {
  const PairModel model = pair_family(AxisSet::u111, 2.0, 200e9, 2.5);
  const auto report = [&](int grains, const char* boundary_bonds) {
    const Config c = default_config({"elastic.cell_elements=27000", fmt::format("grains.count={}", grains),
                                     fmt::format("grains.boundary_bonds={}", boundary_bonds)});
    return elastic_report(with_pair_model(c, model));
  };
  constexpr double noise = 0.0043;
  const ElasticReport single = report(1, "contact_grain");
  const ElasticReport poly = report(100, "contact_grain");
  const ElasticReport poly_mean = report(100, "mean");
  ASSERT_GE(poly.elements, 100u * 250u);
  const CubicBounds bounds = cubic_polycrystal_bounds(single.crystal.C11, single.crystal.C12, single.crystal.C44);
  std::printf("single K %.3f GPa, HS %.3f-%.3f GPa; contact_grain K %.3f G %.3f; mean K %.3f G %.3f\n",
              bounds.K * 1e-9, bounds.G_hs_lower * 1e-9, bounds.G_hs_upper * 1e-9, poly.iso.K * 1e-9,
              poly.iso.G * 1e-9, poly_mean.iso.K * 1e-9, poly_mean.iso.G * 1e-9);
  EXPECT_NEAR(poly.iso.K / bounds.K, 1.0, noise);
  EXPECT_GT(poly.iso.G, bounds.G_hs_lower * (1.0 - noise));
  EXPECT_LT(poly.iso.G, bounds.G_hs_upper * (1.0 + noise));
  EXPECT_NEAR(poly.crystal.zener, 1.0, 2 * noise);  // isotropic
  EXPECT_GT(poly_mean.iso.K, bounds.K * (1.0 + noise));
  EXPECT_GT(poly_mean.iso.G, bounds.G_hs_upper * (1.0 + noise));
}

TEST(Anisotropy, MaterialTable) {
  point_at_source_data();
  // Values of data/cubic_elastic_constants.csv (docs/derivations.md §1.7: Cu,
  // Simmons & Wang / Hirth & Lothe).
  const CubicTarget cu = material_constants("cu");
  EXPECT_DOUBLE_EQ(cu.C11, 168.4e9);
  EXPECT_DOUBLE_EQ(cu.C12, 121.4e9);
  EXPECT_DOUBLE_EQ(cu.C44, 75.4e9);
  EXPECT_GE(material_table().size(), 30u);
  try {
    material_constants("unobtainium");
    FAIL() << "an unknown id must be an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unobtainium"), std::string::npos);
    EXPECT_NE(what.find("cu, ni"), std::string::npos) << "the message lists the valid ids";
  }
}

// Materials with C12 <= C44 and a Zener ratio the model reaches are fitted within 5 % on the default
// probe cell (about 1 200 elements, what `demcp fit` uses); Si needs <111> lobes (Z = 1.56), Cr <100>
// lobes (Z = 0.69). A 485-element cell reaches too narrow a Zener range for Cr. The fitted
// parameters, run through the ordinary configuration path, give back the achieved constants (to the
// relaxation tolerance).
TEST(Anisotropy, FitReachesMaterialsInsideTheDomain) {
  point_at_source_data();
  const Config base = default_config({});
  for (const char* id : {"si", "cr"}) {
    const CubicTarget t = material_constants(id);
    const FitResult r = fit_pair_model(t, base);
    EXPECT_TRUE(r.reachable) << id << ": " << r.reason;
    EXPECT_NEAR(r.achieved.C11 / t.C11, 1.0, 0.05) << id;
    EXPECT_NEAR(r.achieved.C12 / t.C12, 1.0, 0.05) << id;
    EXPECT_NEAR(r.achieved.C44 / t.C44, 1.0, 0.05) << id;
    EXPECT_EQ(r.parameters.normal.axes, std::string(id) == "si" ? AxisSet::u111 : AxisSet::u100);
    if (std::string(id) == "si") {
      const ElasticReport again = elastic_report(with_pair_model(base, r.parameters));
      EXPECT_NEAR(again.crystal.C11 / r.achieved.C11, 1.0, 1e-3);
      EXPECT_NEAR(again.crystal.C12 / r.achieved.C12, 1.0, 1e-3);
      EXPECT_NEAR(again.crystal.C44 / r.achieved.C44, 1.0, 1e-3);
    }
  }
}

// Out of reach: Au has C12/C44 = 3.7 (positive Cauchy pressure far beyond what relaxation gives,
// docs/derivations.md §1.4, §1.7); Na has C12 < C44 but Z = 8.1. Both are reported unreachable, with the
// nearest point and the reason.
TEST(Anisotropy, FitMarksMaterialsOutsideTheDomain) {
  point_at_source_data();
  const Config base = periodic_config(kSmallCell, {});
  FitOptions options;
  options.probe_iterations = 1;
  const FitResult au = fit_pair_model(material_constants("au"), base, options);
  EXPECT_FALSE(au.reachable);
  EXPECT_NE(au.reason.find("Cauchy"), std::string::npos) << au.reason;
  const FitResult na = fit_pair_model(material_constants("na"), base, options);
  EXPECT_FALSE(na.reachable);
  EXPECT_NE(na.reason.find("Zener"), std::string::npos) << na.reason;
  EXPECT_EQ(na.reason.find("Cauchy"), std::string::npos) << na.reason;
  for (const FitResult* r : {&au, &na}) {
    EXPECT_GT(r->achieved.C11, 0.0);
    EXPECT_GT(r->achieved.C44, 0.0);
    const std::string json = fit_json(*r);
    EXPECT_NE(json.find("\"reachable\": false"), std::string::npos);
    EXPECT_NE(json.find("\"C12_Pa\""), std::string::npos);
  }
}

// Every affine point of the map obeys the pairwise bound C12 <= C44 (docs/derivations.md eq. 1.3, exact for
// any fabric); the probe point lies below its affine twin (relaxation, §1.2).
TEST(Anisotropy, DomainMapObeysThePairwiseBound) {
  DomainOptions o;
  o.aspects = {0.5, 2.0, 8.0};
  o.stiffness_ratios = {0.5, 2.5, 100.0};
  o.probes = {{AxisSet::u111, 2.0, 2.5}};
  const DomainMap map = domain_map(periodic_config(kSmallCell, {}), o);
  ASSERT_EQ(map.points.size(), 2u * 9u + 1u);
  for (const DomainPoint& p : map.points) {
    if (p.probe) continue;
    EXPECT_LE(p.C12, p.C44 * (1.0 + 1e-12)) << p.aspect << " " << p.stiffness_ratio;
  }
  const DomainPoint& probe = map.points.back();
  ASSERT_TRUE(probe.probe);
  const auto twin = std::find_if(map.points.begin(), map.points.end(), [&](const DomainPoint& p) {
    return !p.probe && p.axes == probe.axes && p.aspect == probe.aspect && p.stiffness_ratio == probe.stiffness_ratio;
  });
  ASSERT_NE(twin, map.points.end());
  EXPECT_LT(probe.C11, twin->C11);
  EXPECT_LT(probe.C44, twin->C44);
}

// The whole reference table at the default probe cell (about 2 minutes on one core;
// scripts/fit_all_materials.sh prints the table). Reached within 5 %: every material that meets the
// pairwise model's necessary condition C12 <= C44 (docs/derivations.md §1.4) with a Zener ratio inside the
// range the fit's family reaches on this cell (0.69, Cr and NaCl, to 1.83, GaAs). Marked unreachable
// with the reason named: positive Cauchy pressure beyond what relaxation gives (C12/C44 >= 2; the
// nearest points found reach 1.0-1.8) and Zener ratios far outside that range (Li, Na, CuZn above 8,
// KCl 0.38).
TEST(Anisotropy, FitAllMaterials) {
  point_at_source_data();
  const Config base = default_config({});
  std::printf("%-18s %8s %8s %8s | %8s %8s %8s | %7s %7s %7s | %s\n", "id", "C11", "C12", "C44", "C11_fit", "C12_fit",
              "C44_fit", "e11%", "e12%", "e44%", "reachable / reason");
  int inside = 0, cauchy = 0, zener_out = 0;
  for (const MaterialEntry& m : material_table()) {
    const FitResult r = fit_pair_model(m.constants, base);
    std::printf("%-18s %8.1f %8.1f %8.1f | %8.1f %8.1f %8.1f | %+7.1f %+7.1f %+7.1f | %s\n", m.id.c_str(),
                m.constants.C11 * 1e-9, m.constants.C12 * 1e-9, m.constants.C44 * 1e-9, r.achieved.C11 * 1e-9,
                r.achieved.C12 * 1e-9, r.achieved.C44 * 1e-9, 100 * r.rel_error[0], 100 * r.rel_error[1],
                100 * r.rel_error[2], r.reachable ? "yes" : ("no: " + r.reason).c_str());
    std::fflush(stdout);
    const CubicTarget& t = m.constants;
    const double zener = 2 * t.C44 / (t.C11 - t.C12);
    if (t.C12 <= t.C44 && zener >= 0.69 && zener <= 1.83) {
      ++inside;
      EXPECT_TRUE(r.reachable) << m.id << ": " << r.reason;
      for (double e : r.rel_error) EXPECT_LE(std::abs(e), 0.05) << m.id;
    }
    if (t.C12 >= 2 * t.C44) {
      ++cauchy;
      EXPECT_FALSE(r.reachable) << m.id;
      EXPECT_NE(r.reason.find("Cauchy"), std::string::npos) << m.id << ": " << r.reason;
    }
    if (zener > 8 || zener < 0.4) {
      ++zener_out;
      EXPECT_FALSE(r.reachable) << m.id;
      EXPECT_NE(r.reason.find("Zener"), std::string::npos) << m.id << ": " << r.reason;
    }
  }
  EXPECT_EQ(inside, 10);
  EXPECT_EQ(cauchy, 8);     // Al, Au, Ag, Pb, Pt, Pd, Nb, V
  EXPECT_EQ(zener_out, 4);  // Li, Na, CuZn, KCl
}
