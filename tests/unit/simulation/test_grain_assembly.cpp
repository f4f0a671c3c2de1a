// SPDX-License-Identifier: MIT
// Grains as the configuration gives them (docs/model.md §2.3): a count or a mean size, orientations random,
// fixed, or one per grain from a file; conflicting or mismatched input is an InputError naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "demcp/crystal/orientation.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

constexpr double kEdge = 3e-3;  // periodic cell of the default radii: about 485 elements

Config cell(std::vector<std::string> settings) {
  settings.insert(settings.begin(), {"specimen.shape=periodic", fmt::format("specimen.size=[{0}, {0}, {0}]", kEdge)});
  return default_config(settings);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("demcp_test_grain_assembly_" + name);
  std::ofstream(p) << text;
  return p.string();
}

// The bounding box of the elements is the seeds' box: its volume over the mean grain volume.
TEST(GrainAssembly, MeanSizeSetsTheGrainCount) {
  const double size = 1e-3;
  const System s = build_assembly(cell({fmt::format("grains.mean_size={}", size)})).system;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : s.elements.x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double expected = (hi - lo).prod() / (std::numbers::pi / 6 * size * size * size);
  EXPECT_EQ(static_cast<double>(s.model.grain_g.size()), std::round(expected));
  EXPECT_NEAR(static_cast<double>(s.model.grain_g.size()), kEdge * kEdge * kEdge / (std::numbers::pi / 6 * 1e-9), 3.0);
  EXPECT_THROW(build_assembly(cell({"grains.mean_size=1e-3", "grains.count=5"})), InputError);
}

TEST(GrainAssembly, OrientationsFromAFileOnePerGrain) {
  constexpr double deg = std::numbers::pi / 180.0;
  const std::string file = write_file("three.csv", "phi1,Phi,phi2\n0,0,0\n30,45,60\n90,10,270\n");
  const System s =
      build_assembly(cell({"grains.count=3", "grains.orientation=file", "grains.orientation_file=" + file})).system;
  ASSERT_EQ(s.model.grain_g.size(), 3u);
  EXPECT_LT((s.model.grain_g[1] - sample_to_crystal(quat_from_bunge(30 * deg, 45 * deg, 60 * deg))).norm(), 1e-14);
  EXPECT_LT((s.model.grain_g[2] - sample_to_crystal(quat_from_bunge(90 * deg, 10 * deg, 270 * deg))).norm(), 1e-14);
  for (const auto& settings : {std::vector<std::string>{"grains.count=4", "grains.orientation=file",
                                                        "grains.orientation_file=" + file},
                               std::vector<std::string>{"grains.count=3", "grains.orientation=file"}}) {
    try {
      build_assembly(cell(settings));
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("grains.orientation_file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace demcp
