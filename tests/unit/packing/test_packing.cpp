// SPDX-License-Identifier: MIT
// Packings: files from other codes (Yade SpherePack text, CSV), lattices, the random packing's density,
// and the dog-bone outline (docs/model.md §2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "demcp/packing/packing.hpp"
#include "demcp/packing/specimen.hpp"
#include "demcp/util/error.hpp"

using namespace demcp;
namespace fs = std::filesystem;

namespace {
fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("demcp_packing_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(PackingFile, ReadsYadeSpherePackText) {
  // Yade's SpherePack.save writes "x y z r" per line after a comment header (plus a clump id column).
  const fs::path p = write("yade.txt", "##PERIODIC:: 0 0 0\n1e-3 2e-3 3e-3 1e-4 -1\n\n2e-3 2e-3 3e-3 2e-4 -1\n");
  const Packing k = read_packing_file(p.string());
  ASSERT_EQ(k.x.size(), 2u);
  EXPECT_DOUBLE_EQ(k.radius[1], 2e-4);
  // Positions are shifted so the packing's bounding box starts at 0; relative positions are kept.
  EXPECT_DOUBLE_EQ((k.x[1] - k.x[0]).x(), 1e-3);
  EXPECT_DOUBLE_EQ(k.x[0].y(), 2e-4);  // y - (lowest y - largest radius reaching down) = 2e-3 - (2e-3 - 2e-4)
}

TEST(PackingFile, ReadsCsvWithNamedColumnsInAnyOrder) {
  const fs::path p = write("pack.csv", "radius,z,y,x\n1e-4,3e-3,2e-3,1e-3\n1e-4,3e-3,2e-3,1.2e-3\n");
  const Packing k = read_packing_file(p.string());
  ASSERT_EQ(k.x.size(), 2u);
  EXPECT_DOUBLE_EQ(k.radius[0], 1e-4);
  EXPECT_NEAR((k.x[1] - k.x[0]).x(), 2e-4, 1e-18);
}

TEST(PackingFile, BadFilesNameTheFileAndLine) {
  try {
    read_packing_file(write("bad.txt", "1 2 3 0.1\n1 2 x 0.1\n").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("packing.file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_packing_file(write("neg.txt", "1 2 3 -0.1\n").string()), InputError);
  EXPECT_THROW(read_packing_file("/nonexistent/pack.txt"), InputError);
  EXPECT_THROW(read_packing_file(write("nocol.csv", "x,y,z\n1,2,3\n").string()), InputError);
}

// A value that is not a finite number (strtod reads "nan" and "inf") or a radius that is not positive
// is an error naming the file and line; such a sphere was dropped silently (outside every specimen).
TEST(PackingFile, NonFiniteValuesNameTheLine) {
  const auto message = [](const std::string& name, const std::string& text) {
    try {
      read_packing_file(write(name, text).string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string nan_x = message("nan.txt", "0 0 0 1e-4\nnan 0 0 1e-4\n");
  EXPECT_NE(nan_x.find("nan.txt:2:"), std::string::npos) << nan_x;
  EXPECT_NE(nan_x.find("not a finite number"), std::string::npos) << nan_x;
  EXPECT_NE(message("inf.csv", "x,y,z,r\n0,0,0,1e-4\n1e-3,0,0,1e-4\n2e-3,0,0,inf\n").find("inf.csv:4:"),
            std::string::npos);
  EXPECT_NE(message("nanr.txt", "0 0 0 nan\n").find("nanr.txt:1:"), std::string::npos);
}

// Two spheres closer than half their contact distance are a duplicate or a broken export: refused with
// both lines (they ended in exit 3 at step 100, the bond of zero length giving NaN forces).
TEST(PackingFile, CoincidentOrDeeplyOverlappingSpheresNameBothLines) {
  const std::string text = "# x y z r\n0 0 0 1e-4\n2e-4 0 0 1e-4\n4e-4 0 0 1e-4\n0 0 0 1e-4\n";
  try {
    read_packing_file(write("dup.txt", text).string());
    FAIL() << "a duplicated sphere was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dup.txt:5:"), std::string::npos) << m;
    EXPECT_NE(m.find("line 2"), std::string::npos) << m;
    EXPECT_NE(m.find("packing.file"), std::string::npos) << m;
  }
  // Centres 0.4 contact distances apart: refused; 0.97 (a residual overlap of 3 %): kept.
  EXPECT_THROW(read_packing_file(write("deep.txt", "0 0 0 1e-4\n0.8e-4 0 0 1e-4\n").string()), InputError);
  EXPECT_EQ(read_packing_file(write("touch.txt", "0 0 0 1e-4\n1.94e-4 0 0 1e-4\n").string()).x.size(), 2u);
}

TEST(PackingFile, DeepOverlapSearchFindsTheFirstPairWhateverTheExtent) {
  // Far-apart spheres (a dense grid over this extent would need 1e600 cells) and unequal radii.
  const std::vector<Vec3> x{{0, 0, 0}, {1e300, 0, 0}, {5e-3, 0, 0}, {-1e300, 1e300, 0}, {5.4e-3, 0, 0}, {0, 1.5e-3, 0}};
  const std::vector<double> r{1e-3, 1e-3, 1e-3, 1e-3, 1e-4, 1e-3};
  const auto pair = find_deep_overlap(x, r);
  ASSERT_TRUE(pair.has_value());
  // (2, 4): 0.4e-3 apart, below (1e-3 + 1e-4)/2; (0, 5) at 1.5e-3 is above 1e-3 and is no pair.
  EXPECT_EQ(pair->first, 2u);
  EXPECT_EQ(pair->second, 4u);
  EXPECT_FALSE(find_deep_overlap({{0, 0, 0}, {1.5e-3, 0, 0}}, {1e-3, 1e-3}).has_value());
}

// Found by fuzz_packing_file: values beyond a double's range and empty CSV fields were read as
// packings (an infinite radius; the columns after an empty field shifted left).
TEST(PackingFile, RefusesNonFiniteValuesAndEmptyFields) {
  const auto says = [](const fs::path& p, const std::string& text) {
    try {
      read_packing_file(p.string());
      ADD_FAILURE() << p << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(p.filename().string() + ":2: " + text), std::string::npos) << e.what();
    }
  };
  says(write("inf.txt", "0 0 0 1e-3\n1e-3 0 0 11e308\n"), "'11e308' is not a finite number");
  says(write("nan.txt", "0 0 0 1e-3\nnan 0 0 1e-3\n"), "'nan' is not a finite number");
  says(write("empty.csv", "id,x,y,z,radius\n0,0,0,,2,1e-3\n"), "field 4 is empty");
  says(write("trailing.csv", "x,y,z,r\n0,0,0,1e-3,\n"), "field 5 is empty");
  // Finite values whose bounding box is not.
  EXPECT_THROW(read_packing_file(write("wide.txt", "1e308 0 0 1\n-1e308 0 0 1\n").string()), InputError);
  // Blanks around CSV fields are still fine.
  EXPECT_EQ(read_packing_file(write("blanks.csv", "x, y, z, r\n 0 ,0, 0 , 1e-3 \r\n").string()).x.size(), 1u);
}

TEST(Lattice, CountsAndTouchingSpheres) {
  const Packing fcc = lattice_packing(LatticeType::fcc, 0.5, {3, 3, 3});
  EXPECT_EQ(fcc.x.size(), 108u);
  // Touching spheres: the solid fraction is the lattice's packing fraction, π/(3√2) for FCC.
  EXPECT_NEAR(solid_fraction(fcc), M_PI / (3 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(solid_fraction(lattice_packing(LatticeType::bcc, 0.5, {3, 3, 3})), M_PI * std::sqrt(3.0) / 8, 1e-12);
  EXPECT_NEAR(solid_fraction(lattice_packing(LatticeType::sc, 0.5, {3, 3, 3})), M_PI / 6, 1e-12);
}

TEST(RandomPacking, ReachesTheTargetPorosityDeterministically) {
  RandomPackingParams p;
  p.box = Vec3(3e-3, 3e-3, 3e-3);
  p.radius_min = 1.5e-4;
  p.radius_max = 2.5e-4;
  p.porosity = 0.38;
  const Packing a = random_packing(p), b = random_packing(p);
  // The element count is chosen from the mean sphere volume, so the solid fraction matches the
  // target to the sampling error of the radii (a few per cent for ~700 spheres).
  EXPECT_NEAR(solid_fraction(a), 1 - p.porosity, 0.03);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t k = 0; k < a.x.size(); ++k) EXPECT_EQ(a.x[k], b.x[k]);
  for (double r : a.radius) {
    EXPECT_GE(r, p.radius_min);
    EXPECT_LE(r, p.radius_max);
  }
}

TEST(Specimen, DogboneOutlineFollowsAstmProportions) {
  SpecimenGeometry g;  // D = 5 mm, gauge 4D, fillet radius D, grips 1.5D × D
  EXPECT_DOUBLE_EQ(g.radius_at(0), 2.5e-3);
  EXPECT_DOUBLE_EQ(g.radius_at(9.99e-3), 2.5e-3);
  // The fillet is tangent to the gauge and meets the grip radius after sqrt(r² - (r - Δr)²).
  EXPECT_NEAR(g.fillet_length(), std::sqrt(25e-6 - 3.75e-3 * 3.75e-3), 1e-15);
  EXPECT_NEAR(g.radius_at(10e-3 + g.fillet_length()), 3.75e-3, 1e-12);
  EXPECT_DOUBLE_EQ(g.radius_at(g.total_length() / 2), 3.75e-3);
  EXPECT_NEAR(g.gauge_area(), M_PI * 6.25e-6, 1e-18);
  EXPECT_TRUE(g.contains(Vec3(0, 2.4e-3, 0)));
  EXPECT_FALSE(g.contains(Vec3(0, 2.6e-3, 0)));
  EXPECT_TRUE(g.contains(Vec3(0, 3.7e-3, 0.5 * g.total_length() - 1e-4)));
}
