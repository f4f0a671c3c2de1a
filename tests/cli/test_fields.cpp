// SPDX-License-Identifier: MIT
// `demcp fields REF.vtu CUR.vtu` (docs/model.md §8): on an FCC block deformed affinely D²min is zero to
// round-off and the cage strain is the imposed one (docs/derivations.md §8 T12); one displaced neighbour
// gives D²min = 0.75|δ|²; bad input is exit 2; between a run's first and last frames it reproduces the run's
// own fields. Then the plotting scripts run on that small run's outputs (a broken script fails here).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../support/cli.hpp"
#include "demcp/core/math.hpp"
#include "demcp/io/vtu_reader.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/util/locations.hpp"

namespace fs = std::filesystem;
using demcp::Mat3;
using demcp::Vec3;
using demcp::test::Result;
using demcp::test::run_demcp;
using demcp::python_interpreter;
using demcp::python_plot_problem;
using demcp::test::run_shell;

using demcp::test::source_dir;

namespace {

fs::path scratch(const std::string& name) { return demcp::test::scratch_dir("fields_" + name); }


// An FCC block of cells³ unit cells (a = 1 m, as in T12) with its nearest-neighbour bonds.
struct Lattice {
  std::vector<Vec3> x;
  std::vector<std::int64_t> lines;
  std::size_t centre = 0;  // a site with its whole 12-neighbour shell
};

Lattice fcc(int cells) {
  Lattice L;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3& b : basis) L.x.push_back(Vec3(i, j, k) + b);
  const Vec3 middle = Vec3::Constant(static_cast<double>(cells / 2));
  for (std::size_t p = 0; p < L.x.size(); ++p) {
    if ((L.x[p] - middle).norm() < 1e-9) L.centre = p;
    for (std::size_t q = p + 1; q < L.x.size(); ++q)
      if (std::abs((L.x[q] - L.x[p]).norm() - std::sqrt(0.5)) < 1e-9) {
        L.lines.push_back(static_cast<std::int64_t>(p));
        L.lines.push_back(static_cast<std::int64_t>(q));
      }
  }
  return L;
}

// A frame as demcp run writes it (radius, the bonds' state), with the elements at x.
void write_frame(const fs::path& path, const std::vector<Vec3>& x, const std::vector<std::int64_t>& lines,
                 double radius = std::sqrt(0.125)) {
  std::vector<double> xyz;
  for (const Vec3& p : x) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  const std::vector<double> r(x.size(), radius);
  const std::vector<std::int32_t> state(lines.size() / 2, 0);
  demcp::write_vtu(path, x.size(), xyz.data(), {{"radius", 1, r.data()}}, {}, lines.size() / 2, lines.data(), {},
                   {{"state", 1, state.data()}});
}

std::vector<Vec3> deformed(const std::vector<Vec3>& x, const Mat3& F) {
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(F * p);
  return y;
}

const std::vector<double>& field(const demcp::VtuData& d, const std::string& name) {
  return d.point_fields.at(name).values;
}

// Runs `demcp fields` from the undeformed block to `x` and reads the result back.
demcp::VtuData fields_of(const fs::path& d, const Lattice& L, const std::vector<Vec3>& x) {
  write_frame(d / "ref.vtu", L.x, L.lines);
  write_frame(d / "cur.vtu", x, L.lines);
  const Result r = run_demcp("fields " + (d / "ref.vtu").string() + " " + (d / "cur.vtu").string() + " --out " +
                             (d / "out.vtu").string());
  EXPECT_EQ(r.code, 0) << r.output;
  return demcp::read_vtu(d / "out.vtu");
}

}  // namespace

TEST(Fields, AffineShearGivesZeroD2minAndTheImposedStrain) {
  const fs::path d = scratch("shear");
  const Lattice L = fcc(3);
  Mat3 F = Mat3::Identity();
  F(0, 1) = 0.02;
  const demcp::VtuData out = fields_of(d, L, deformed(L.x, F));
  ASSERT_EQ(out.n_points, L.x.size());
  const auto& E = field(out, "green_lagrange_strain");
  const auto& cage = out.point_fields.at("cage_size").values;
  for (std::size_t e = 0; e < out.n_points; ++e) {
    ASSERT_GE(cage[e], 3) << e;
    // Affine: every cage (even a corner's 3 neighbours) is fitted exactly; round-off is ~1e-16 of |X|² = 0.5.
    EXPECT_LT(field(out, "d2min")[e], 1e-28) << e;
    EXPECT_LT(field(out, "d2min_affine")[e], 1e-28) << e;
    EXPECT_NEAR(E[9 * e + 1], 0.010000, 1e-12) << e;  // E_xy = F_xy / 2
    EXPECT_NEAR(E[9 * e + 3], 0.010000, 1e-12) << e;  // symmetric
    EXPECT_NEAR(E[9 * e + 4], 2.0e-4, 1e-12) << e;    // E_yy = F_xy² / 2
    EXPECT_NEAR(E[9 * e + 0], 0.0, 1e-12) << e;
    EXPECT_NEAR(field(out, "shear_strain")[e], 0.0100007, 5e-8) << e;  // T12, 6 significant digits
    EXPECT_NEAR(field(out, "volumetric_strain")[e], 2.0e-4 / 3, 1e-12) << e;
  }
  EXPECT_EQ(cage[L.centre], 12);
}

TEST(Fields, UniaxialStretchGivesTheImposedStrain) {
  const fs::path d = scratch("uniaxial");
  const Lattice L = fcc(3);
  const Mat3 F = Vec3(1.01, 1, 1).asDiagonal();
  const demcp::VtuData out = fields_of(d, L, deformed(L.x, F));
  for (std::size_t e = 0; e < out.n_points; ++e) {
    EXPECT_NEAR(field(out, "green_lagrange_strain")[9 * e], 0.010050, 1e-12) << e;  // (1.01² − 1)/2
    EXPECT_NEAR(field(out, "shear_strain")[e], 0.005802, 5e-7) << e;               // E_xx/√3
    EXPECT_LT(field(out, "d2min")[e], 1e-28) << e;
  }
}

TEST(Fields, OneDisplacedNeighbourGivesThreeQuartersOfItsSquaredDisplacement) {
  const fs::path d = scratch("displaced");
  const Lattice L = fcc(3);
  std::vector<Vec3> x = L.x;
  const Vec3 delta(0.003, -0.001, 0.002);
  // The centre's first bonded neighbour moves by δ; D²min = (1 − h_kk)|δ|² with h_kk = 1/4 (T12).
  std::size_t neighbour = 0;
  for (std::size_t b = 0; b < L.lines.size(); b += 2)
    if (L.lines[b] == static_cast<std::int64_t>(L.centre) || L.lines[b + 1] == static_cast<std::int64_t>(L.centre)) {
      neighbour = static_cast<std::size_t>(L.lines[b] == static_cast<std::int64_t>(L.centre) ? L.lines[b + 1] : L.lines[b]);
      break;
    }
  x[neighbour] += delta;
  const demcp::VtuData out = fields_of(d, L, x);
  EXPECT_NEAR(field(out, "d2min")[L.centre], 1.0500e-5, 1e-9 * 1.05e-5);
  EXPECT_NEAR(field(out, "d2min")[L.centre], 0.75 * delta.squaredNorm(), 1e-9 * 1.05e-5);
  // Displacement is CUR − REF.
  EXPECT_NEAR(field(out, "displacement")[3 * neighbour], delta.x(), 1e-15);
}

TEST(Fields, BadInputIsExitTwoNamingTheFile) {
  const fs::path d = scratch("bad");
  const Lattice small = fcc(2), large = fcc(3);
  write_frame(d / "small.vtu", small.x, small.lines);
  write_frame(d / "large.vtu", large.x, large.lines);
  std::ofstream(d / "text.vtu") << "<?xml version=\"1.0\"?>\n<html>not a frame</html>\n";
  write_frame(d / "other_radii.vtu", small.x, small.lines, 0.2);
  const auto fields = [&](const std::string& a, const std::string& b) {
    return run_demcp("fields " + (d / a).string() + " " + (d / b).string() + " --out " + (d / "out.vtu").string());
  };
  for (const auto& [a, b, named] : std::vector<std::array<std::string, 3>>{{"missing.vtu", "small.vtu", "missing.vtu"},
                                                                           {"small.vtu", "text.vtu", "text.vtu"},
                                                                           {"small.vtu", "large.vtu", "large.vtu"},
                                                                           {"small.vtu", "other_radii.vtu", "radii"}}) {
    const Result r = fields(a, b);
    EXPECT_EQ(r.code, 2) << a << " " << b << ": " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.vtu"));
  }
  // A truncated frame: the arrays run past its end.
  const std::string whole = [&] {
    std::ifstream in(d / "large.vtu", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(d / "cut.vtu", std::ios::binary) << whole.substr(0, whole.size() / 2);
  const Result cut = fields("large.vtu", "cut.vtu");
  EXPECT_EQ(cut.code, 2) << cut.output;
  EXPECT_NE(cut.output.find("trunc"), std::string::npos) << cut.output;
}

namespace {
// A small run (about 1 700 elements, ~ seconds) with frames every 100 steps; shared by the tests below.
class SmallRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("run");
    const Result r = run_demcp(
        "run --quiet --max-steps 300 --set specimen.shape=cylinder --set specimen.gauge_diameter=3e-3"
        " --set specimen.gauge_length=6e-3 --set output.record_every=20 --set output.vtk_every=100"
        " --set bonds.shear_strength=0.3e9 --set loading.velocity=20 --set output.plot=false --out " +
        (dir_ / "run").string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static fs::path frame(int step) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.vtu", step);
    return dir_ / "run" / "vtk" / "frames" / name;
  }
  // The run may end before --max-steps (fracture): the last frame it wrote.
  static fs::path last_frame() {
    fs::path last;
    for (const auto& f : fs::directory_iterator(dir_ / "run" / "vtk" / "frames"))
      if (last.empty() || f.path().filename() > last.filename()) last = f.path();
    return last;
  }
  static inline fs::path dir_;
};
}  // namespace

TEST_F(SmallRun, FieldsFromTheFirstFrameReproduceTheRunsOwnFields) {
  // The run's frames use each element's original bonds against the initial state; with REF = the
  // first frame (every bond intact) the cages and the sums are the same, so the values agree to round-off.
  const fs::path out = dir_ / "fields.vtu";
  const Result r = run_demcp("fields " + frame(0).string() + " " + last_frame().string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const demcp::VtuData run = demcp::read_vtu(last_frame()), mine = demcp::read_vtu(out);
  ASSERT_EQ(run.n_points, mine.n_points);
  double shear_max = 0;
  for (const std::string name : {"d2min", "d2min_affine", "shear_strain", "volumetric_strain", "green_lagrange_strain"}) {
    const auto &a = field(run, name), &b = field(mine, name);
    ASSERT_EQ(a.size(), b.size()) << name;
    double scale = 0;
    for (const double v : a) scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-12 * scale) << name << " " << k;
  }
  for (const double s : field(run, "shear_strain")) shear_max = std::max(shear_max, s);
  EXPECT_GT(shear_max, 1e-4);  // the comparison is not between two zero fields
  EXPECT_EQ(field(mine, "coordination"), field(run, "coordination"));
}

TEST_F(SmallRun, PlottingScriptsWritePngs) {
  // scripts/plot_cross_section.py on a frame, scripts/plot_paper_figures.py on a results folder whose
  // six runs are this one (the figures' content is not the point: a broken script is).
  const fs::path figures = dir_ / "figures", results = dir_ / "results";
  fs::create_directories(figures);
  fs::create_directories(results);
  for (const char* name : {"case1", "case2", "case3", "hardening_self", "hardening_neighbour", "hardening_exponential"})
    fs::copy(dir_ / "run", results / name, fs::copy_options::recursive);
  const std::string py = python_interpreter() + " " + (source_dir() / "scripts").string();
  if (const std::string problem = python_plot_problem(python_interpreter()); !problem.empty()) GTEST_SKIP() << problem;
  for (const std::string f : {"d2min", "shear_strain"}) {
    const fs::path png = figures / (f + ".png");
    const Result r = run_shell(py + "/plot_cross_section.py " + last_frame().string() + " --field " + f + " --axis x --out " +
                               png.string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_GT(fs::exists(png) ? fs::file_size(png) : 0, 1000u) << png;
  }
  const Result bad = run_shell(py + "/plot_cross_section.py " + last_frame().string() + " --field nonsense --out " +
                               (figures / "bad.png").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  const Result all = run_shell(py + "/plot_paper_figures.py " + results.string() + " --out " + figures.string());
  EXPECT_EQ(all.code, 0) << all.output;
  for (const char* png : {"paper_fig6a_cases.png", "paper_fig7_hardening.png", "paper_cross_sections_case1.png",
                          "paper_cross_sections_case3.png"})
    EXPECT_GT(fs::exists(figures / png) ? fs::file_size(figures / png) : 0, 1000u) << png;
}
