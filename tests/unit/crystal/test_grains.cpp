// SPDX-License-Identifier: MIT
// Grain seeds, Voronoi / Laguerre assignment against brute force, and the Neper .tess reader on
// hand-written fixtures (layout of neperfepx/neper doc/fileformat.rst).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "demcp/crystal/grains.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

std::vector<int> brute_force(const std::vector<Vec3>& points, const std::vector<Vec3>& seeds,
                             const std::vector<double>& weights) {
  std::vector<int> out;
  for (const Vec3& x : points) {
    int best = 0;
    double best_d = INFINITY;
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      const double d = (x - seeds[s]).squaredNorm() - (weights.empty() ? 0.0 : weights[s] * weights[s]);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(s);
      }
    }
    out.push_back(best);
  }
  return out;
}

// Points in a box larger than the seeds' box, so some lie outside the seed grid.
std::vector<Vec3> test_points(int n) { return random_grain_seeds(n, Vec3(-0.3, -0.2, -0.4), Vec3(1.3, 1.2, 1.1), 99); }

TEST(AssignGrains, VoronoiMatchesBruteForce) {
  const std::vector<Vec3> seeds = random_grain_seeds(300, Vec3::Zero(), Vec3::Ones(), 1);
  const std::vector<Vec3> points = test_points(20000);
  EXPECT_EQ(assign_grains(points, seeds, {}), brute_force(points, seeds, {}));
}

TEST(AssignGrains, LaguerreMatchesBruteForce) {
  const std::vector<Vec3> seeds = random_grain_seeds(300, Vec3::Zero(), Vec3(2.0, 1.0, 0.5), 2);
  const std::vector<Vec3> points = test_points(20000);
  for (double wmax : {0.05, 0.6}) {
    std::vector<double> w(seeds.size());
    for (std::size_t s = 0; s < w.size(); ++s) w[s] = wmax * std::fmod(0.618034 * (s + 1), 1.0);
    EXPECT_EQ(assign_grains(points, seeds, w), brute_force(points, seeds, w)) << wmax;
  }
}

TEST(AssignGrains, DegenerateSeedSets) {
  const std::vector<Vec3> points = test_points(5000);
  std::vector<Vec3> planar = random_grain_seeds(50, Vec3(0, 0, 0.5), Vec3(1, 1, 0.5), 3);
  EXPECT_EQ(assign_grains(points, planar, {}), brute_force(points, planar, {}));
  const std::vector<Vec3> single{Vec3(0.5, 0.5, 0.5)};
  EXPECT_EQ(assign_grains(points, single, {}), std::vector<int>(points.size(), 0));
  EXPECT_THROW(assign_grains(points, {}, {}), InputError);
  EXPECT_THROW(assign_grains(points, single, {1.0, 2.0}), InputError);
}

// Uniform seeds: inside the box, mean at the centre within 5 standard errors (sigma = L/sqrt(12)).
TEST(GrainSeeds, UniformAndDeterministic) {
  const Vec3 lo(-1, 0, 2), hi(3, 1, 2.5);
  const int n = 20000;
  const std::vector<Vec3> s = random_grain_seeds(n, lo, hi, 8);
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : s) {
    ASSERT_TRUE((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all());
    mean += x / n;
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(mean[k], 0.5 * (lo[k] + hi[k]), 5.0 * (hi[k] - lo[k]) / std::sqrt(12.0 * n));
  EXPECT_EQ(random_grain_seeds(100, lo, hi, 8)[37], s[37]);
  EXPECT_NE(random_grain_seeds(100, lo, hi, 9)[37], s[37]);
  EXPECT_TRUE(random_grain_seeds(0, lo, hi, 8).empty());
}

// --- Neper .tess reader -----------------------------------------------------------------------

std::string fixture(const std::string& ori_block) {
  return "***tess\n"
         " **format\n"
         "   2.0\n"
         " **general\n"
         "   3 standard\n"
         " **cell\n"
         "   3\n"
         "  *id\n"
         "   4 7 9\n"
         "  *seed\n"
         "   2 0.75 0.25 0.50 0.10\n"
         "   1 0.25 0.50 0.50 0.00\n"
         "   3 0.50 0.75 0.25 0.20\n" +
         ori_block +
         "  *crysym\n"
         "   cubic\n"
         " **vertex\n"
         "   1\n"
         "   1 0.0 0.0 0.0 0\n"
         "***end\n";
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("demcp_test_grains_" + name + ".tess");
  std::ofstream(p) << text;
  return p.string();
}

// Passive rotation by angle t about z: g = Rz(t)^T, so g maps sample (cos t, sin t, 0) to crystal x.
Mat3 passive_z(double t) {
  Mat3 g;
  g << std::cos(t), std::sin(t), 0, -std::sin(t), std::cos(t), 0, 0, 0, 1;
  return g;
}

TEST(NeperTess, ReadsCellsAndSeeds) {
  const Tessellation t = read_neper_tess(write_file("seeds", fixture("")));
  EXPECT_EQ(t.ids, (std::vector<int>{4, 7, 9}));
  ASSERT_EQ(t.seeds.size(), 3u);
  EXPECT_EQ(t.seeds[0], Vec3(0.25, 0.50, 0.50));
  EXPECT_EQ(t.seeds[1], Vec3(0.75, 0.25, 0.50));
  EXPECT_EQ(t.weights, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_TRUE(t.orientations.empty());
}

TEST(NeperTess, OrientationDescriptors) {
  const double t30 = std::tan(15.0 * std::numbers::pi / 180.0);  // Rodrigues |r| = tan(omega/2), omega = 30 deg
  const std::string rod = fmt::format("   0 0 {:.17g}\n   0 0 {:.17g}\n   0 0 0\n", t30, -t30);
  const double pi = std::numbers::pi;
  {  // passive Rodrigues: 30 deg about +z and -z
    const Tessellation t = read_neper_tess(write_file("rodp", fixture("  *ori\n   rodrigues:passive\n" + rod)));
    EXPECT_LT((sample_to_crystal(t.orientations[0]) - passive_z(pi / 6)).norm(), 1e-14);
    EXPECT_LT((sample_to_crystal(t.orientations[1]) - passive_z(-pi / 6)).norm(), 1e-14);
    EXPECT_LT((sample_to_crystal(t.orientations[2]) - Mat3::Identity()).norm(), 1e-15);
  }
  for (const std::string des : {"rodrigues:active", "rodrigues"}) {  // Neper's default convention is active
    const Tessellation t = read_neper_tess(write_file("roda", fixture("  *ori\n   " + des + "\n" + rod)));
    EXPECT_LT((sample_to_crystal(t.orientations[0]) - passive_z(-pi / 6)).norm(), 1e-14) << des;
  }
  {  // passive quaternion (cos 45, sin 45, 0, 0): 90 deg about x, g = Rx(90)^T maps sample y to crystal -z
    const std::string q = "   0.70710678118654752 0.70710678118654752 0 0\n   1 0 0 0\n   -2 0 0 0\n";
    const Tessellation t = read_neper_tess(write_file("qp", fixture("  *ori\n   quaternion:passive\n" + q)));
    Mat3 g;
    g << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    EXPECT_LT((sample_to_crystal(t.orientations[0]) - g).norm(), 1e-14);
    EXPECT_EQ(t.orientations[2].w(), 1.0);  // normalised, w >= 0
    const Tessellation ta = read_neper_tess(write_file("qa", fixture("  *ori\n   quaternion:active\n" + q)));
    EXPECT_LT((sample_to_crystal(ta.orientations[0]) - g.transpose()).norm(), 1e-14);
  }
  {  // Bunge angles in degrees; Rowenhorst et al. 2015 reference row 0 of g for (10, 20, 30)
    const std::string e = "   10 20 30\n   0 0 0\n   90 0 0\n";
    const Tessellation t = read_neper_tess(write_file("ep", fixture("  *ori\n   euler-bunge:passive\n" + e)));
    const Mat3 g = sample_to_crystal(t.orientations[0]);
    EXPECT_NEAR(g(0, 0), 0.7713, 1e-4);
    EXPECT_NEAR(g(0, 1), 0.6131, 1e-4);
    EXPECT_NEAR(g(0, 2), 0.1710, 1e-4);
    EXPECT_LT((sample_to_crystal(t.orientations[2]) - passive_z(pi / 2)).norm(), 1e-15);
    const Tessellation ta = read_neper_tess(write_file("ea", fixture("  *ori\n   euler-bunge:active\n" + e)));
    EXPECT_LT((sample_to_crystal(ta.orientations[0]) - g.transpose()).norm(), 1e-15);
  }
}

// The error of `read` (a .tess file by default) names the file and the line, and says what was expected.
void expect_input_error(const std::string& path, const std::string& where, const std::string& what,
                        const std::function<void(const std::string&)>& read = [](const std::string& p) {
                          read_neper_tess(p);
                        }) {
  try {
    read(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":" + where + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(NeperTess, MalformedFilesNameFileLineAndExpectation) {
  const std::string full = fixture("");
  // Cut after line 12, inside *seed: the third seed row is missing.
  std::string cut;
  for (std::size_t pos = 0, line = 0; line < 12; ++line) {
    const std::size_t eol = full.find('\n', pos);
    cut += full.substr(pos, eol - pos + 1);
    pos = eol + 1;
  }
  expect_input_error(write_file("cut", cut), "12", "expected a seed id but the file ends");
  const std::string no_end = full.substr(0, full.find("***end"));
  expect_input_error(write_file("noend", no_end), "18", "expected ***end");
  std::string bad_number = full;
  bad_number.replace(bad_number.find("0.25 0.50 0.50"), 4, "0.2x");
  expect_input_error(write_file("badnum", bad_number), "12", "expected a seed coordinate but found '0.2x'");
  expect_input_error(write_file("rotmat", fixture("  *ori\n   rotmat:passive\n")), "15", "orientation descriptor");
  expect_input_error(write_file("conv", fixture("  *ori\n   rodrigues:sideways\n")), "15", "':active' or ':passive'");
  std::string no_seed = full;
  no_seed.erase(no_seed.find("  *seed"), no_seed.find("  *crysym") - no_seed.find("  *seed"));
  expect_input_error(write_file("noseed", no_seed), "12", "*seed");
  expect_input_error(write_file("fmt", "***tess\n **format\n   3.4\n"), "3", "format version 2.x");
  EXPECT_THROW(read_neper_tess("/nonexistent/demcp.tess"), InputError);
}

// grains.orientation_file: Bunge angles in degrees or unit quaternions (w first), one per grain, in
// the same passive convention as the rest of the code (orientation.hpp, DAMASK).
TEST(OrientationFile, EulerDegreesAndQuaternionsInGrainOrder) {
  constexpr double deg = std::numbers::pi / 180.0;
  const std::vector<Quat> eu = read_orientation_file(
      write_file("ori_euler", "# grain orientations\nphi1,Phi,phi2\n10,20,30\n\n200, 90, 45\n"));
  ASSERT_EQ(eu.size(), 2u);
  EXPECT_LT((sample_to_crystal(eu[0]) - sample_to_crystal(quat_from_bunge(10 * deg, 20 * deg, 30 * deg))).norm(), 1e-14);
  EXPECT_LT((sample_to_crystal(eu[1]) - sample_to_crystal(quat_from_bunge(200 * deg, 90 * deg, 45 * deg))).norm(), 1e-14);
  // Columns by name, in any order; a 90 degree passive rotation about z and its negated twin.
  const double c = std::cos(std::numbers::pi / 4), sn = std::sin(std::numbers::pi / 4);
  const std::vector<Quat> qu = read_orientation_file(write_file(
      "ori_quat", fmt::format("x y z w\n0 0 {0:.17g} {1:.17g}\n0 0 {2:.17g} {3:.17g}\n", sn, c, -sn, -c)));
  ASSERT_EQ(qu.size(), 2u);
  EXPECT_LT((sample_to_crystal(qu[0]) - passive_z(std::numbers::pi / 2)).norm(), 1e-14);
  EXPECT_GE(qu[1].w(), 0.0);  // stored with w >= 0, the same rotation
  EXPECT_LT((sample_to_crystal(qu[1]) - passive_z(std::numbers::pi / 2)).norm(), 1e-14);
}

TEST(OrientationFile, MalformedFilesNameFileAndLine) {
  const auto expect_error = [](const std::string& path, const std::string& where, const std::string& what) {
    expect_input_error(path, where, what, [](const std::string& p) { read_orientation_file(p); });
  };
  expect_error(write_file("ori_header", "a,b,c\n1,2,3\n"), "1", "phi1, Phi, phi2");
  expect_error(write_file("ori_short", "phi1,Phi,phi2\n1,2,3\n4,5\n"), "3", "expected 3 columns, found 2");
  expect_error(write_file("ori_nan", "phi1,Phi,phi2\n1,2x,3\n"), "2", "'2x' (column 2) is not a number");
  expect_error(write_file("ori_norm", "w,x,y,z\n1,0,0,0\n0.5,0,0,0\n"), "3", "not a unit quaternion");
  expect_error(write_file("ori_key", "w,x,y,z\n2,0,0,0\n"), "2", "(key 'grains.orientation_file')");
  EXPECT_THROW(read_orientation_file("/nonexistent/orientations.csv"), InputError);
}

}  // namespace
}  // namespace demcp
