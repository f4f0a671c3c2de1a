// SPDX-License-Identifier: MIT
// `demcp texture FRAME.vtu` (docs/texture.md) on synthetic frames: a <100> fibre along the tensile
// axis is all <100> and peaks at kappa / 3 m.r.d. in the centre of the {100} pole figure; random
// orientations give the cones' solid-angle fractions within 3 sigma; the gauge section is the middle
// half of the reference length, or --gauge, along --axis; bad input is exit 2 naming the file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "../support/cli.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/util/locations.hpp"

namespace fs = std::filesystem;
using demcp::Quat;
using demcp::Vec3;
using demcp::test::Result;
using demcp::test::run_demcp;
using demcp::test::run_shell;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

fs::path scratch(const std::string& name) { return demcp::test::scratch_dir("texture_" + name); }

struct Frame {
  std::vector<Vec3> x;             // current positions
  std::vector<Vec3> displacement;  // written when not empty
  std::vector<double> orientation;  // `width` values per element, written when not empty
  int width = 4;
};

// Elements evenly along the z axis from -10 mm to 10 mm (in their reference positions), each with q(k).
template <class Orientation>
Frame line_frame(int n, Orientation q) {
  Frame f;
  for (int k = 0; k < n; ++k) {
    f.x.emplace_back(0, 0, -10e-3 + 20e-3 * (k + 0.5) / n);
    const Quat o = q(k);
    f.orientation.insert(f.orientation.end(), {o.w(), o.x(), o.y(), o.z()});
  }
  return f;
}

// As demcp run writes frames: radius, displacement, grain, and the bonds' state (no bonds here).
void write(const fs::path& path, const Frame& f) {
  std::vector<double> xyz, disp;
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    xyz.insert(xyz.end(), {f.x[k].x(), f.x[k].y(), f.x[k].z()});
    const Vec3 u = f.displacement.empty() ? Vec3::Zero() : f.displacement[k];
    disp.insert(disp.end(), {u.x(), u.y(), u.z()});
  }
  const std::vector<double> r(f.x.size(), 1e-4);
  const std::vector<std::int32_t> grain(f.x.size(), 0);
  std::vector<demcp::VtuField> fields{{"radius", 1, r.data()}};
  if (!f.displacement.empty()) fields.push_back({"displacement", 3, disp.data()});
  if (!f.orientation.empty()) fields.push_back({"orientation", f.width, f.orientation.data()});
  demcp::write_vtu(path, f.x.size(), xyz.data(), fields, {{"grain", 1, grain.data()}}, 0, nullptr, {}, {});
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// demcp texture ARGS; without `plot` the figure is not drawn (a plotting interpreter that fails:
// matplotlib's start costs more than the rest), so only the JSON and the printed lines are checked.
Result texture(const std::string& args, bool plot = false) {
  if (plot) return run_demcp("texture " + args);
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  return run_shell("DEMCP_PYTHON=/bin/false " + std::string(exe) + " texture " + args);
}

Quat random_q(int k) { return demcp::random_orientation(5, static_cast<std::uint64_t>(k)); }

// [001] along the sample z axis, turned about it by a different angle for each element.
Quat cube_fibre_q(int k) { return demcp::quat_from_bunge(0.37 * k, 0, 0); }

TEST(TextureCli, ACubeFibreIsAllHundredAndPeaksAtTheCentre) {
  const fs::path dir = scratch("cube");
  write(dir / "f.vtu", line_frame(400, cube_fibre_q));
  const Result r = texture((dir / "f.vtu").string() + " --out " + (dir / "t.png").string(), true);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(dir / "t.json");
  // The middle half of 400 evenly spaced elements.
  EXPECT_EQ(j["elements"], 200);
  EXPECT_EQ(j["elements_in_frame"], 400);
  EXPECT_EQ(j["fibre_fractions"]["100"], 1.0);
  EXPECT_EQ(j["fibre_fractions"]["110"], 0.0);
  EXPECT_EQ(j["fibre_fractions"]["111"], 0.0);
  // Every [001] pole at the centre cell's centre: 4 pi / 3 * K(0) / 2 = kappa / (3 (1 - e^-2kappa)).
  const double kappa = std::log(2.0) / (1 - std::cos(5 * kDeg));
  EXPECT_NEAR(j["pole_figures"]["100"]["max_mrd"].get<double>(), kappa / 3, 1e-9 * kappa);
  EXPECT_NEAR(j["pole_figures"]["100"]["mean_mrd"].get<double>(), 1.0, 0.01);
  // The tensile axis is [001] for all: the inverse pole figure peaks in its [001] corner cell.
  const auto& ipf = j["inverse_pole_figure"];
  EXPECT_EQ(ipf["mrd"][0][0].get<double>(), std::stod(fmt::format("{:.4g}", ipf["max_mrd"].get<double>())));
  EXPECT_NE(r.output.find("<100> 1.0000, <110> 0.0000, <111> 0.0000"), std::string::npos) << r.output;
  if (demcp::python_plot_problem(demcp::python_interpreter()).empty()) {
    ASSERT_TRUE(fs::exists(dir / "t.png")) << r.output;
    std::ifstream png(dir / "t.png", std::ios::binary);
    char magic[4]{};
    png.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    EXPECT_GT(fs::file_size(dir / "t.png"), 10000u);
  }
}

TEST(TextureCli, RandomOrientationsGiveTheConesSolidAngles) {
  const fs::path dir = scratch("random");
  const int n = 4000;
  write(dir / "f.vtu", line_frame(n, random_q));
  const Result r = texture((dir / "f.vtu").string() + " --gauge=-1:1 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(dir / "f_texture.json");  // the default: beside the frame
  EXPECT_EQ(j["elements"], n);
  for (const char* family : {"100", "110", "111"}) {
    const double p = j["random_fibre_fractions"][family], f = j["fibre_fractions"][family];
    const double cones = std::string(family) == "100" ? 6 : std::string(family) == "110" ? 12 : 8;
    EXPECT_NEAR(p, cones * (1 - std::cos(15 * kDeg)) / 2, 1e-12);
    EXPECT_NEAR(f, p, 3 * std::sqrt(p * (1 - p) / n)) << family;
    EXPECT_NEAR(j["pole_figures"][family]["mean_mrd"].get<double>(), 1.0, 0.01) << family;
  }
  EXPECT_NEAR(j["inverse_pole_figure"]["mean_mrd"].get<double>(), 1.0, 0.02);
}

// The gauge holds the elements by their reference positions (current less displacement), along the
// tensile axis; --axis x with [111] along sample x is all <111>.
TEST(TextureCli, GaugeAndAxis) {
  const fs::path dir = scratch("gauge");
  // [111] along sample x: g x = R^T x = [111]/sqrt 3 for the rotation R taking [111] to x.
  const Quat along_x = Quat::FromTwoVectors(Vec3(1, 1, 1).normalized(), Vec3::UnitX());
  Frame f = line_frame(100, [&](int) { return along_x; });
  for (Vec3& x : f.x) x = Vec3(x.z(), 0, 0);  // the line along x now
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    f.displacement.emplace_back(0.5 * f.x[k].x(), 0, 0);  // stretched by half from its reference
    f.x[k] += f.displacement.back();
  }
  write(dir / "f.vtu", f);
  Result r = texture((dir / "f.vtu").string() + " --axis x --gauge=-2.05e-3:2.05e-3 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json j = read_json(dir / "f_texture.json");
  EXPECT_EQ(j["elements"], 20);  // reference positions every 0.2 mm from -9.9 mm: -1.9 ... 1.9 mm
  EXPECT_EQ(j["fibre_fractions"]["111"], 1.0);
  EXPECT_EQ(j["pole_figures"]["axes"]["centre"], "x");
  EXPECT_EQ(j["gauge"]["chosen_by"], "--gauge");
  r = texture((dir / "f.vtu").string() + " --axis x --force --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  j = read_json(dir / "f_texture.json");
  EXPECT_EQ(j["elements"], 50);
  EXPECT_NEAR(j["gauge"]["from_m"].get<double>(), -4.95e-3, 1e-12);
  // Along z all elements sit at 0: the middle half of nothing is everything.
  r = texture((dir / "f.vtu").string() + " --force --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_json(dir / "f_texture.json")["elements"], 100);
  EXPECT_EQ(read_json(dir / "f_texture.json")["fibre_fractions"]["111"], 0.0);
}

void expect_bad_input(const std::string& args, const std::string& what) {
  const Result r = texture(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << args << "\n" << r.output;
}

TEST(TextureCli, BadInputIsExit2NamingTheFile) {
  const fs::path dir = scratch("bad");
  const std::string frame = (dir / "f.vtu").string();
  expect_bad_input((dir / "missing.vtu").string(), "missing.vtu");

  Frame none = line_frame(10, random_q);
  none.orientation.clear();
  write(frame, none);
  expect_bad_input(frame, frame + "': the frame has no lattice orientations");

  Frame wide = line_frame(10, random_q);
  wide.width = 3;
  wide.orientation.resize(30);
  write(frame, wide);
  expect_bad_input(frame, "field 'orientation' has 3 components per element; expected 4");

  Frame off = line_frame(10, random_q);
  off.orientation[4 * 7] *= 1.01;
  write(frame, off);
  expect_bad_input(frame, "element 7: 'orientation'");
  expect_bad_input(frame, "not a unit quaternion");
  off.orientation[4 * 7] = std::nan("");
  write(frame, off);
  expect_bad_input(frame, "element 7: 'orientation'");

  write(frame, line_frame(10, random_q));
  expect_bad_input(frame + " --gauge=0.5:1", "no elements in the gauge section");
  expect_bad_input(frame + " --gauge=1:0.5", "FROM must be below TO");
  expect_bad_input(frame + " --gauge=a:b", "--gauge a:b: expected FROM:TO");
  expect_bad_input(frame + " --gauge=1", "expected FROM:TO");
  expect_bad_input(frame + " --axis w", "--axis");
  expect_bad_input(frame + " --out " + (dir / "t.svg").string(), "must be a .png file");
  EXPECT_FALSE(fs::exists(dir / "f_texture.json"));

  // An earlier result is kept without --force, replaced with it.
  ASSERT_EQ(texture(frame + " --quiet").code, 0);
  expect_bad_input(frame + " --quiet", "f_texture.json");
  EXPECT_EQ(texture(frame + " --quiet --force").code, 0);
}

}  // namespace
