// SPDX-License-Identifier: MIT
// read_vtu reads back exactly what write_vtu wrote (every array, bit for bit) and refuses files
// that are not such frames with an InputError naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "demcp/io/vtu_reader.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/util/error.hpp"
#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::read_file;
using test::ScratchDir;

TEST(VtuReader, ReadsBackWhatTheWriterWrote) {
  ScratchDir dir;
  const std::vector<double> xyz{0, 0, 0, 1e-3, 0, 0, 0, 1e-3, 1.0 / 3, 0.1, 0.2, 0.3};
  const std::vector<double> radius{1e-4, 2e-4, 3e-4, 0.1 / 3};
  const std::vector<double> disp{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const std::vector<std::int32_t> grain{3, -1, 7, 0};
  const std::vector<std::int64_t> lines{0, 1, 1, 2, 3, 0};
  const std::vector<double> stress{1.5e9, -2e8, 1e-300};
  const std::vector<std::int32_t> state{0, 1, 0};
  write_vtu(dir / "f.vtu", 4, xyz.data(), {{"radius", 1, radius.data()}, {"displacement", 3, disp.data()}},
            {{"grain", 1, grain.data()}}, 3, lines.data(), {{"normal_stress", 1, stress.data()}},
            {{"state", 1, state.data()}});
  const VtuData d = read_vtu(dir / "f.vtu");
  EXPECT_EQ(d.n_points, 4u);
  EXPECT_EQ(d.n_lines, 3u);
  EXPECT_EQ(d.xyz, xyz);
  EXPECT_EQ(d.lines, lines);
  EXPECT_EQ(d.point_fields.at("radius").values, radius);
  EXPECT_EQ(d.point_fields.at("displacement").components, 3);
  EXPECT_EQ(d.point_fields.at("displacement").values, disp);
  EXPECT_EQ(d.point_fields.at("grain").values, std::vector<double>(grain.begin(), grain.end()));
  EXPECT_EQ(d.cell_fields.at("normal_stress").values, stress);  // the vertex cells' padding dropped
  EXPECT_EQ(d.cell_fields.at("state").values, std::vector<double>(state.begin(), state.end()));
}

void expect_refused(const std::filesystem::path& path, const std::string& says) {
  try {
    read_vtu(path);
    ADD_FAILURE() << path << " was read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
  }
}

TEST(VtuReader, RefusesMissingForeignAndTruncatedFiles) {
  ScratchDir dir;
  expect_refused(dir / "missing.vtu", "cannot open");
  std::ofstream(dir / "foreign.vtu") << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"></VTKFile>\n";
  expect_refused(dir / "foreign.vtu", "not a VTU frame written by demcp");
  const std::vector<double> xyz(300, 0.5);
  write_vtu(dir / "whole.vtu", 100, xyz.data(), {}, {}, 0, nullptr, {}, {});
  const std::string bytes = read_file(dir / "whole.vtu");
  std::ofstream(dir / "cut.vtu", std::ios::binary) << bytes.substr(0, bytes.size() - 1200);
  expect_refused(dir / "cut.vtu", "truncated");
}

// Found with fuzz_vtu's seed: 2^61 points make the radius array's byte count 8 × 2^61 wrap to 0, which
// then matched an array of zero bytes, and the reader asked for a vector of 2^61 doubles (an
// std::length_error, not an InputError).
TEST(VtuReader, RefusesCountsTheFileCannotHold) {
  ScratchDir dir;
  const std::vector<double> xyz{0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<double> radius{0, 0, 0};  // 8 zero bytes at data offset 16
  write_vtu(dir / "f.vtu", 3, xyz.data(), {{"radius", 1, radius.data()}}, {}, 0, nullptr, {}, {});
  std::string bytes = read_file(dir / "f.vtu");
  const auto patch = [&](const std::string& from, const std::string& to) {
    const std::size_t at = bytes.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bytes.replace(at, from.size(), to);
  };
  patch("NumberOfPoints=\"3\" NumberOfCells=\"3\"",
        "NumberOfPoints=\"2305843009213693952\" NumberOfCells=\"2305843009213693952\"");
  patch("Name=\"radius\" NumberOfComponents=\"1\" format=\"appended\" offset=\"0\"",
        "Name=\"radius\" NumberOfComponents=\"1\" format=\"appended\" offset=\"16\"");
  std::ofstream(dir / "huge.vtu", std::ios::binary) << bytes;
  expect_refused(dir / "huge.vtu", "more than the file");
}

}  // namespace
}  // namespace demcp
