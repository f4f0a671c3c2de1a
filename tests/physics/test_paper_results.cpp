// SPDX-License-Identifier: MIT
// The paper's results (Truszkowska et al. 2017, Figs. 6a and 7) from its example configs, on smaller
// specimens so each test runs in about a minute on 2 cores (label `long`: `ctest -LE long` skips them):
// the non-hardening cases on a dog-bone of gauge diameter 3.5 mm (6 000 elements), the hardening
// schemes on the paper's small cylinder (examples/paper/hardening_exponential_cylinder.yaml, 2 600
// elements). Thresholds are set from the spread measured over seeds 1-3, or 1-10 for the schemes'
// agreement (numbers in the comments).
// The calibrated Nimonic 75 model (examples/paper/nimonic75.yaml) runs slowly and far, and is checked
// against the reference band itself: about 5 and 10 minutes on one core.
#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "demcp/analysis/localisation.hpp"
#include "demcp/io/vtu_reader.hpp"
#include "demcp/simulation/tensile_run.hpp"

using namespace demcp;
namespace fs = std::filesystem;

namespace {

struct Curve {
  fs::path out;  // the run's output folder
  nlohmann::json summary;
  std::vector<double> strain, stress;  // extensometer strain, stress (Pa)
  std::vector<double> grip;            // grip strain
};

// Runs examples/paper/<example>.yaml with the overrides (by default no frames, no plot) and reads its
// outputs.
Curve run_example(const std::string& example, std::vector<std::string> overrides) {
  const fs::path source = std::getenv("DEMCP_SOURCE_DIR");
  std::string tag = example;
  for (const std::string& o : overrides) tag += "_" + o;
  for (char& c : tag)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const fs::path out = fs::temp_directory_path() / ("demcp_paper_" + std::to_string(getpid())) / tag;
  fs::remove_all(out);
  overrides.insert(overrides.begin(), {"output.vtk=false", "output.plot=false"});
  const Config config = load_config((source / "examples" / "paper" / (example + ".yaml")).string(), overrides);
  RunOptions options;
  options.out_dir = out;
  options.quiet = true;
  run_tensile_test(config, options);
  Curve c;
  c.out = out;
  c.summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  std::ifstream csv(out / "stress_strain.csv");
  std::string line, cell;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, cell, ',');) header.push_back(cell);
  auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t strain = column("strain"), stress = column("stress_Pa"), grip = column("grip_strain");
  while (std::getline(csv, line)) {
    std::vector<double> row;
    for (std::stringstream r(line); std::getline(r, cell, ',');) row.push_back(std::stod(cell));
    c.strain.push_back(row.at(strain));
    c.stress.push_back(row.at(stress));
    c.grip.push_back(row.at(grip));
  }
  return c;
}

double number(const Curve& c, const char* key) { return c.summary.at(key).get<double>(); }

// Mean stress over the records whose strain lies in [lo, hi) before the peak of strain (the
// extensometer strain falls back once the specimen necks outside the marks); NaN if none.
double mean_stress(const Curve& c, double lo, double hi) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < c.strain.size(); ++k) {
    if (k > 0 && c.strain[k] < c.strain[k - 1]) break;
    if (c.strain[k] >= lo && c.strain[k] < hi) {
      sum += c.stress[k];
      ++n;
    }
  }
  return n ? sum / n : NAN;
}

}  // namespace

namespace {

// Grip strain where the stress first falls below loading.fracture_drop (0.3) of its peak, after it.
// The extensometer's strain is no measure of ductility here: once the specimen necks outside its
// marks it falls back (summary.json strain_at_fracture is below strain_at_ultimate).
double grip_strain_at_fracture(const Curve& c) {
  const auto peak = static_cast<std::size_t>(std::max_element(c.stress.begin(), c.stress.end()) - c.stress.begin());
  for (std::size_t k = peak + 1; k < c.stress.size(); ++k)
    if (c.stress[k] < 0.3 * c.stress[peak]) return c.grip[k - 1];
  return NAN;
}

const std::vector<std::string> small_dogbone = {"specimen.gauge_diameter=3.5e-3"};

}  // namespace

TEST(PaperCases, CaseThreeIsTheMostDuctileCaseOneBreaksInTensionCaseThreeInShear) {
  // Measured, seeds 1/2/3: grip strain at fracture Case 1 1.18/1.10/1.10 %, Case 3 1.64/1.71/1.73 %;
  // breaks Case 1 all in tension (25 850 / 0 in shear, seed 1), Case 3 70x more in shear.
  const Curve one = run_example("case1", small_dogbone), three = run_example("case3", small_dogbone);
  EXPECT_TRUE(one.summary.at("fractured").get<bool>());
  EXPECT_TRUE(three.summary.at("fractured").get<bool>());
  EXPECT_GT(number(one, "bonds_broken_tension"), 10 * number(one, "bonds_broken_shear"));
  EXPECT_GT(number(three, "bonds_broken_shear"), 10 * number(three, "bonds_broken_tension"));
  EXPECT_GT(grip_strain_at_fracture(three), grip_strain_at_fracture(one));
  EXPECT_GT(number(three, "strain_at_ultimate"), number(one, "strain_at_ultimate"));
}

TEST(PaperCases, RewiringCreatesBondsInCaseThree) {
  // Measured, seeds 1/2/3: 34/61/46 bonds created (of 20 300); grip strain at fracture 1.70/1.71/1.67 %
  // against 1.64/1.71/1.73 % without rewiring: no effect on ductility that stands out of the seed
  // spread, so none is asserted.
  std::vector<std::string> on = small_dogbone;
  on.push_back("bonds.rewiring=true");
  const Curve c = run_example("case3", on);
  EXPECT_GT(number(c, "bonds_created"), 0);
  EXPECT_TRUE(c.summary.at("fractured").get<bool>());
}

namespace {

// Where a field of a run's last frame localises (analysis/localisation.hpp): the elements with its
// largest `fraction` of values and their clusters over the assembly's bonds (the first frame's lines),
// at the elements' reference positions, against as many elements picked at random.
Localisation localise_last_frame(const Curve& c, const std::string& field, double fraction) {
  std::vector<fs::path> frames;
  for (const auto& f : fs::directory_iterator(c.out / "vtk" / "frames")) frames.push_back(f.path());
  std::sort(frames.begin(), frames.end());
  const VtuData first = read_vtu(frames.front()), last = read_vtu(frames.back());
  std::vector<std::uint32_t> i, j;
  for (std::size_t b = 0; b < first.n_lines; ++b) {
    i.push_back(static_cast<std::uint32_t>(first.lines[2 * b]));
    j.push_back(static_cast<std::uint32_t>(first.lines[2 * b + 1]));
  }
  std::vector<Vec3> x_ref;
  for (std::size_t e = 0; e < first.n_points; ++e) x_ref.emplace_back(first.xyz[3 * e], first.xyz[3 * e + 1], first.xyz[3 * e + 2]);
  const Localisation l = localise(last.point_fields.at(field).values, fraction, i, j, x_ref);
  std::cout << field << ", largest " << fraction * 100 << " %: " << l.marked << " elements in " << l.clusters
            << " clusters, mean size " << l.mean_size() << " (random: " << l.control_mean_size() << "), largest holds "
            << l.largest_share() << " (random: " << l.control_largest_share() << "), its extents "
            << l.extents.sigma.transpose() * 1e3 << " mm, normal at "
            << std::acos(std::abs(l.extents.axes(2, 0))) * 180 / M_PI << " deg to the axis\n";
  return l;
}

// A band across the gauge: one cluster holds a quarter of the marked elements (chance gives a fortieth),
// it is a sheet (thickness below half its width, where a compact group or scatter gives about 1) and
// it spans the cross-section (its width at least half a full disc's R/2).
bool is_band(const Localisation& l, double gauge_radius) {
  return l.largest_share() >= 0.25 && l.extents.sigma[0] <= 0.5 * l.extents.sigma[1] &&
         l.extents.sigma[1] >= 0.5 * gauge_radius / 2;
}

}  // namespace

TEST(PaperCases, CaseOneDilatesInClusters) {
  // The 5 % of elements that dilate most (volumetric_strain of the last frame) group into clusters.
  // Measured, seeds 1/2/3: mean cluster size 25.2/23.5/43.9 elements against 1.14/1.19/1.15 for as many
  // elements picked at random; the largest, half of them, is a crack across the gauge's end.
  std::vector<std::string> frames = small_dogbone;
  frames.insert(frames.end(), {"output.vtk=true", "output.vtk_every=0"});
  const Localisation l = localise_last_frame(run_example("case1", frames), "volumetric_strain", 0.05);
  EXPECT_GE(l.mean_size(), 10 * l.control_mean_size());
}

TEST(PaperCases, CaseThreeShearsInABandCaseOneDoesNot) {
  // The 2 % of elements with the largest shear_strain in the last frame. Measured, seeds 1/2/3: Case 3's
  // largest cluster holds 98/80/30 % of them (random: 2.5/1.6/1.6 %), extents (0.32, 0.84, 0.90)/
  // (0.31, 0.77, 0.86)/(0.22, 0.53, 0.72) mm against R/2 = 0.875 mm, its normal 24/7/44 degrees from the
  // axis. Case 1's: 12/20/11 %, widths 0.31/0.34/0.29 mm: scattered, no band.
  std::vector<std::string> frames = small_dogbone;
  frames.insert(frames.end(), {"output.vtk=true", "output.vtk_every=0"});
  const double gauge_radius = 3.5e-3 / 2;
  EXPECT_TRUE(is_band(localise_last_frame(run_example("case3", frames), "shear_strain", 0.02), gauge_radius));
  EXPECT_FALSE(is_band(localise_last_frame(run_example("case1", frames), "shear_strain", 0.02), gauge_radius));
}

namespace {

// The small cylinder with the scheme and seed given.
Curve cylinder(const std::string& scheme, int seed, std::vector<std::string> extra = {}) {
  extra.push_back("hardening.scheme=" + scheme);
  extra.push_back("seed=" + std::to_string(seed));
  return run_example("hardening_exponential_cylinder", extra);
}

}  // namespace

TEST(Hardening, SelfSchemeRaisesTheFlowStressWithStrain) {
  // Measured (mean stress over the strain window, MPa), seeds 1/2/3: scheme (i) 1166/1153/1126 at 1-1.5 %,
  // 1316/1289/1253 at 2-3 %, 1372/1255/1309 at 3-4 %; without hardening 1266/1136 at 2-3 % (seeds 1/2),
  // and by 3-4 % it has fractured or fallen (1179, seed 1).
  const Curve self = cylinder("self", 1), none = cylinder("none", 1);
  EXPECT_GT(mean_stress(self, 0.03, 0.04), mean_stress(self, 0.01, 0.015));
  EXPECT_GT(mean_stress(self, 0.02, 0.03), mean_stress(none, 0.02, 0.03));
}

TEST(Hardening, SmallerAlphaHardensMore) {
  // Scheme (iii): α = 2 reaches ln(h0/cutoff)/α = 3.7 mean diameters, α = 20 only 0.37, which is
  // closer than any neighbouring bond centre, so α = 20 hardens the re-formed bond alone (its run is
  // bit-identical to scheme (i)). Same packing, so the comparison is paired.
  const Curve a2 = cylinder("exponential", 1, {"hardening.alpha=2"}), a20 = cylinder("exponential", 1, {"hardening.alpha=20"});
  EXPECT_GT(mean_stress(a2, 0.02, 0.03), mean_stress(a20, 0.02, 0.03));
  EXPECT_GT(mean_stress(a2, 0.03, 0.04), mean_stress(a20, 0.03, 0.04));
  EXPECT_GT(number(a2, "ultimate_stress_Pa"), number(a20, "ultimate_stress_Pa"));
}

TEST(Hardening, SchemesAgreeWithinThePackingSpreadNeighbourAboveSelfOnEachPacking) {
  // Mean stress at 2-3 % strain of each scheme ((i) self, (ii) neighbour, (iii) exponential α = 5) on
  // packings 1-10. Scheme (ii) is scheme (i) plus 0.2 % on the bonds sharing an element, so on the same
  // packing it must flow higher. The paper found the schemes insensitive: the difference of any two
  // schemes' means must be below the spread of one scheme over packings (the pooled standard deviation).
  // Measured: means (i) 1280, (ii) 1316, (iii) 1296 MPa, standard deviations 32, 44, 35 (pooled 38) MPa;
  // (ii) lies 0.7-4.7 % above (i), packing by packing.
  const std::vector<std::string> schemes = {"self", "neighbour", "exponential"};
  const int packings = 10;
  std::vector<std::vector<double>> flow(schemes.size());
  for (int seed = 1; seed <= packings; ++seed)
    for (std::size_t k = 0; k < schemes.size(); ++k) flow[k].push_back(mean_stress(cylinder(schemes[k], seed), 0.02, 0.03));
  std::vector<double> mean(schemes.size());
  double pooled_variance = 0;
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    for (double f : flow[k]) mean[k] += f / packings;
    double variance = 0;
    for (double f : flow[k]) variance += (f - mean[k]) * (f - mean[k]) / (packings - 1);
    pooled_variance += variance / static_cast<double>(schemes.size());
    std::cout << schemes[k] << ": mean " << mean[k] / 1e6 << " MPa, standard deviation " << std::sqrt(variance) / 1e6
              << " MPa over " << packings << " packings\n";
  }
  for (int p = 0; p < packings; ++p) EXPECT_GT(flow[1][p], flow[0][p]) << "packing " << p + 1;
  for (std::size_t a = 0; a < schemes.size(); ++a)
    for (std::size_t b = a + 1; b < schemes.size(); ++b)
      EXPECT_LT(std::abs(mean[a] - mean[b]), std::sqrt(pooled_variance)) << schemes[a] << " against " << schemes[b];
}

namespace {

// One point of the Nimonic 75 600 °C estimate with its band (data/nimonic75_600C_estimate.csv).
struct BandPoint {
  double strain, target, low, high;  // strain, reference stress and its band (Pa)
};

std::vector<BandPoint> nimonic75_band() {
  std::ifstream csv(fs::path(std::getenv("DEMCP_SOURCE_DIR")) / "data" / "nimonic75_600C_estimate.csv");
  std::vector<BandPoint> band;
  std::string line;
  bool header = true;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (std::exchange(header, false)) continue;
    std::vector<double> cells;
    std::string cell;
    for (std::stringstream r(line); std::getline(r, cell, ',');) cells.push_back(std::stod(cell));
    if (cells.at(0) > 0) band.push_back({cells.at(0), cells.at(1) * 1e6, cells.at(2) * 1e6, cells.at(3) * 1e6});
  }
  return band;
}

// Stress where the extensometer strain first reaches eps, linear between records; NaN if never.
double stress_at(const Curve& c, double eps) {
  for (std::size_t k = 1; k < c.strain.size(); ++k)
    if (c.strain[k] >= eps) {
      const double t = (eps - c.strain[k - 1]) / (c.strain[k] - c.strain[k - 1]);
      return c.stress[k - 1] + t * (c.stress[k] - c.stress[k - 1]);
    }
  return NAN;
}

}  // namespace

TEST(Nimonic75, CalibratedModelStaysInTheReferenceBandToTenPercent) {
  // examples/paper/nimonic75.yaml as shipped (0.0625 m/s), stopped past 10 % strain. Measured
  // (seed 1): 191, 237, 261, 284, 334, 377, 404 MPa at 0.109, 0.33, 1, 2, 5, 8, 10 %.
  const std::vector<BandPoint> band = nimonic75_band();
  ASSERT_EQ(band.size(), 7u);
  const Curve c = run_example("nimonic75", {"loading.max_strain=0.102"});
  for (const BandPoint& p : band) {
    const double s = stress_at(c, p.strain);
    std::cout << "strain " << p.strain * 100 << " %: " << s / 1e6 << " MPa, reference " << p.target / 1e6 << " MPa ("
              << (s / p.target - 1) * 100 << " %), band " << p.low / 1e6 << "-" << p.high / 1e6 << " MPa\n";
    EXPECT_GE(s, p.low) << "at strain " << p.strain;
    EXPECT_LE(s, p.high) << "at strain " << p.strain;
  }
}

TEST(Nimonic75, CalibratedModelStretchesPastThirtyPercentAndPeaksInTheReferenceBand) {
  // At twice the shipped rate (0.125 m/s, half the run time; its stress lies within 2 % of the shipped
  // rate's to 10 %), on to fracture: it must stretch past 30 % (the paper's specimens broke before 8 %)
  // and its ultimate stress must lie in the reference's 560-630 MPa (docs/validation.md,
  // an estimate). Measured: ultimate 605 MPa at 30.2 %, fracture at 34.7 % (seed 1); 597 MPa at 28.0 %,
  // fracture at 47.2 % (seed 2).
  const Curve c = run_example("nimonic75", {"loading.velocity=0.125"});
  EXPECT_TRUE(c.summary.at("fractured").get<bool>());
  EXPECT_GE(*std::max_element(c.strain.begin(), c.strain.end()), 0.30);
  const double ultimate = number(c, "ultimate_stress_Pa");
  EXPECT_GE(ultimate, 560e6);
  EXPECT_LE(ultimate, 630e6);
}
