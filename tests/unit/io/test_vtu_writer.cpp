// SPDX-License-Identifier: MIT
// VTU frames read back by an independent reader of the VTK XML appended-raw layout (VTK file formats:
// each appended array is a header_type byte count followed by its bytes, at `offset` after the '_'),
// and the .pvd collection checked as XML after every change.
#include "demcp/io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <regex>
#include <stdexcept>

#include "demcp/util/locations.hpp"
#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::list_dir;
using test::read_file;
using test::ScratchDir;

struct ArrayTag {
  std::string section;  // PointData, CellData, Points or Cells
  std::map<std::string, std::string> attr;
};

struct VtuFile {
  std::map<std::string, std::string> vtkfile;
  std::map<std::string, std::string> piece;
  std::vector<ArrayTag> arrays;
  std::string raw;  // everything after the '_' that opens the appended block
};

std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> a;
  static const std::regex re(R"re((\w+)="([^"]*)")re");
  for (std::sregex_iterator it(tag.begin(), tag.end(), re), end; it != end; ++it) a[(*it)[1]] = (*it)[2];
  return a;
}

VtuFile parse_vtu(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  const std::string open = "<AppendedData encoding=\"raw\">";
  const std::size_t appended = text.find(open);
  if (appended == std::string::npos) throw std::runtime_error("no raw AppendedData");
  const std::size_t underscore = text.find('_', appended + open.size());
  if (underscore == std::string::npos) throw std::runtime_error("no '_' before the appended data");
  VtuFile f;
  f.raw = text.substr(underscore + 1);
  const std::string header = text.substr(0, appended);
  std::string section;
  for (std::size_t lt = header.find('<'); lt != std::string::npos; lt = header.find('<', lt + 1)) {
    const std::size_t gt = header.find('>', lt);
    const std::string tag = header.substr(lt, gt - lt + 1);
    for (const char* s : {"PointData", "CellData", "Points", "Cells"})
      if (tag.starts_with(std::string("<") + s + ">") || tag.starts_with(std::string("<") + s + " ")) section = s;
    if (tag.starts_with("<VTKFile ")) f.vtkfile = attributes(tag);
    if (tag.starts_with("<Piece ")) f.piece = attributes(tag);
    if (tag.starts_with("<DataArray ")) f.arrays.push_back({section, attributes(tag)});
  }
  return f;
}

const ArrayTag& find_array(const VtuFile& f, const std::string& section, const std::string& name) {
  for (const auto& a : f.arrays)
    if (a.section == section && a.attr.count("Name") && a.attr.at("Name") == name) return a;
  throw std::runtime_error("no array " + section + "/" + name);
}

// The values of one appended array; checks that its byte count is a whole number of T.
template <class T>
std::vector<T> values(const VtuFile& f, const ArrayTag& a) {
  const std::uint64_t offset = std::stoull(a.attr.at("offset"));
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, f.raw.data() + offset, sizeof bytes);
  EXPECT_EQ(bytes % sizeof(T), 0u);
  EXPECT_LE(offset + sizeof bytes + bytes, f.raw.size());
  std::vector<T> v(bytes / sizeof(T));
  std::memcpy(v.data(), f.raw.data() + offset + sizeof bytes, v.size() * sizeof(T));
  return v;
}

template <class T>
std::vector<T> values(const VtuFile& f, const std::string& section, const std::string& name) {
  return values<T>(f, find_array(f, section, name));
}

// The arrays must tile the appended block exactly, in offset order, and the file must close after it.
void expect_blocks_tile_appended_data(const VtuFile& f) {
  std::vector<std::uint64_t> offsets;
  for (const auto& a : f.arrays) offsets.push_back(std::stoull(a.attr.at("offset")));
  std::sort(offsets.begin(), offsets.end());
  std::uint64_t expected = 0;
  for (const std::uint64_t off : offsets) {
    EXPECT_EQ(off, expected);
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, f.raw.data() + off, sizeof bytes);
    expected = off + sizeof bytes + bytes;
  }
  EXPECT_EQ(f.raw.substr(expected), "\n  </AppendedData>\n</VTKFile>\n");
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(VtuWriter, SmallFrameReadsBackExactly) {
  ScratchDir dir;
  const auto path = dir / "frame.vtu";
  const std::size_t n = 4;
  const std::vector<double> xyz{0.0, -0.0, 1e-300, std::numbers::pi, 2.5, -3.25, 1.0 / 3.0, 7e10, -1e-9, 4.0, 5.0, 6.0};
  const std::vector<double> radius{1e-5, 2e-5, 3e-5, 4e-5};
  std::vector<double> displacement(3 * n), eps(9 * n);
  for (std::size_t i = 0; i < displacement.size(); ++i) displacement[i] = 0.1 * static_cast<double>(i) - 0.7;
  for (std::size_t i = 0; i < eps.size(); ++i) eps[i] = std::sqrt(static_cast<double>(i));
  const std::vector<std::int32_t> grain{7, -1, 2147483647, 0};
  const std::size_t n_lines = 3;
  const std::vector<std::int64_t> lines{0, 1, 1, 2, 3, 0};
  const std::vector<double> sigma{1.5e8, -2.5e8, std::numeric_limits<double>::denorm_min()};
  const std::vector<double> shear2{1, 2, 3, 4, 5, 6};
  const std::vector<std::int32_t> state{1, 2, 3};

  write_vtu(path, n, xyz.data(),
            {{"radius", 1, radius.data()}, {"displacement", 3, displacement.data()}, {"eps_local", 9, eps.data()}},
            {{"grain", 1, grain.data()}}, n_lines, lines.data(),
            {{"normal_stress", 1, sigma.data()}, {"shear_pair", 2, shear2.data()}}, {{"state", 1, state.data()}});
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"frame.vtu"});

  const VtuFile f = parse_vtu(path);
  EXPECT_EQ(f.vtkfile.at("type"), "UnstructuredGrid");
  EXPECT_EQ(f.vtkfile.at("header_type"), "UInt64");
  EXPECT_EQ(f.vtkfile.at("byte_order"), "LittleEndian");
  EXPECT_EQ(f.piece.at("NumberOfPoints"), "4");
  EXPECT_EQ(f.piece.at("NumberOfCells"), "7");
  expect_blocks_tile_appended_data(f);

  // Points: the only array in <Points>, 3 components, the same bits.
  const auto points_tag =
      std::find_if(f.arrays.begin(), f.arrays.end(), [](const ArrayTag& a) { return a.section == "Points"; });
  ASSERT_NE(points_tag, f.arrays.end());
  EXPECT_EQ(points_tag->attr.at("type"), "Float64");
  EXPECT_EQ(points_tag->attr.at("NumberOfComponents"), "3");
  const auto p = values<double>(f, *points_tag);
  ASSERT_EQ(p.size(), xyz.size());
  for (std::size_t i = 0; i < xyz.size(); ++i) EXPECT_TRUE(same_bits(p[i], xyz[i])) << i;

  EXPECT_EQ(values<double>(f, "PointData", "radius"), radius);
  EXPECT_EQ(values<double>(f, "PointData", "displacement"), displacement);
  EXPECT_EQ(find_array(f, "PointData", "eps_local").attr.at("NumberOfComponents"), "9");
  EXPECT_EQ(values<double>(f, "PointData", "eps_local"), eps);
  EXPECT_EQ(find_array(f, "PointData", "grain").attr.at("type"), "Int32");
  EXPECT_EQ(values<std::int32_t>(f, "PointData", "grain"), grain);

  // Cells: 4 vertices (one point each) then 3 lines (two points each).
  EXPECT_EQ(values<std::int64_t>(f, "Cells", "connectivity"), (std::vector<std::int64_t>{0, 1, 2, 3, 0, 1, 1, 2, 3, 0}));
  EXPECT_EQ(values<std::int64_t>(f, "Cells", "offsets"), (std::vector<std::int64_t>{1, 2, 3, 4, 6, 8, 10}));
  EXPECT_EQ(values<std::uint8_t>(f, "Cells", "types"), (std::vector<std::uint8_t>{1, 1, 1, 1, 3, 3, 3}));

  // Cell data: zero on the vertex cells, the given values on the line cells.
  EXPECT_EQ(values<double>(f, "CellData", "normal_stress"), (std::vector<double>{0, 0, 0, 0, 1.5e8, -2.5e8, sigma[2]}));
  EXPECT_EQ(find_array(f, "CellData", "shear_pair").attr.at("NumberOfComponents"), "2");
  EXPECT_EQ(values<double>(f, "CellData", "shear_pair"),
            (std::vector<double>{0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(values<std::int32_t>(f, "CellData", "state"), (std::vector<std::int32_t>{0, 0, 0, 0, 1, 2, 3}));
}

TEST(VtuWriter, LargeFrameCrossesChunkBoundariesExactly) {
  ScratchDir dir;
  const auto path = dir / "big.vtu";
  const std::size_t n = 20011;  // more than two of the writer's 8192-value chunks, not a multiple
  const std::size_t n_lines = 30007;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> xyz(3 * n);
  for (auto& x : xyz) x = u(rng);
  std::vector<std::int64_t> lines(2 * n_lines);
  for (auto& l : lines) l = static_cast<std::int64_t>(rng() % n);
  std::vector<double> strain(n_lines);
  for (auto& s : strain) s = u(rng);
  write_vtu(path, n, xyz.data(), {}, {}, n_lines, lines.data(), {{"bond_strain", 1, strain.data()}}, {});

  const VtuFile f = parse_vtu(path);
  expect_blocks_tile_appended_data(f);
  const auto conn = values<std::int64_t>(f, "Cells", "connectivity");
  const auto offsets = values<std::int64_t>(f, "Cells", "offsets");
  const auto types = values<std::uint8_t>(f, "Cells", "types");
  ASSERT_EQ(offsets.size(), n + n_lines);
  ASSERT_EQ(types.size(), n + n_lines);
  ASSERT_EQ(conn.size(), n + 2 * n_lines);
  // Walk the cells as a reader does: cell c spans conn[offsets[c-1], offsets[c]).
  std::int64_t begin = 0;
  for (std::size_t c = 0; c < n + n_lines; ++c) {
    const bool vertex = c < n;
    ASSERT_EQ(types[c], vertex ? 1 : 3) << c;
    ASSERT_EQ(offsets[c] - begin, vertex ? 1 : 2) << c;
    if (vertex) {
      ASSERT_EQ(conn[begin], static_cast<std::int64_t>(c));
    } else {
      ASSERT_EQ(conn[begin], lines[2 * (c - n)]);
      ASSERT_EQ(conn[begin + 1], lines[2 * (c - n) + 1]);
    }
    begin = offsets[c];
  }
  const auto s = values<double>(f, "CellData", "bond_strain");
  ASSERT_EQ(s.size(), n + n_lines);
  for (std::size_t c = 0; c < n; ++c) ASSERT_EQ(s[c], 0.0);
  for (std::size_t b = 0; b < n_lines; ++b) ASSERT_TRUE(same_bits(s[n + b], strain[b])) << b;
  EXPECT_EQ(values<double>(f, *std::find_if(f.arrays.begin(), f.arrays.end(),
                                            [](const ArrayTag& a) { return a.section == "Points"; })),
            xyz);
}

TEST(VtuWriter, FrameWithoutBondsHasOnlyVertexCells) {
  ScratchDir dir;
  const auto path = dir / "nobonds.vtu";
  const std::vector<double> xyz{1, 2, 3, 4, 5, 6};
  write_vtu(path, 2, xyz.data(), {}, {}, 0, nullptr, {{"bond_strain", 1, nullptr}}, {});
  const VtuFile f = parse_vtu(path);
  EXPECT_EQ(f.piece.at("NumberOfCells"), "2");
  expect_blocks_tile_appended_data(f);
  EXPECT_EQ(values<std::uint8_t>(f, "Cells", "types"), (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(values<double>(f, "CellData", "bond_strain"), (std::vector<double>{0, 0}));
}

TEST(VtuWriter, LineToMissingPointThrowsAndWritesNothing) {
  ScratchDir dir;
  const std::vector<double> xyz{0, 0, 0, 1, 1, 1};
  const std::vector<std::int64_t> lines{0, 2};
  EXPECT_THROW(write_vtu(dir / "bad.vtu", 2, xyz.data(), {}, {}, 1, lines.data(), {}, {}), std::invalid_argument);
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

// Python's own XML parser on the .pvd: the number of DataSet entries, or nullopt if it fails to parse.
std::optional<int> python_count_datasets(const std::filesystem::path& pvd) {
  const std::string cmd = python_interpreter() + " -c \"import sys, xml.etree.ElementTree as E; "
                          "r = E.parse(sys.argv[1]).getroot(); assert r.tag == 'VTKFile'; "
                          "print(len(r.find('Collection').findall('DataSet')))\" '" +
                          pvd.string() + "' 2>/dev/null";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  char buf[64] = {};
  const bool got = std::fgets(buf, sizeof buf, pipe) != nullptr;
  const int status = ::pclose(pipe);
  if (!got || status != 0) return std::nullopt;
  return std::stoi(buf);
}

bool have_python() { return !python_interpreter().empty(); }

TEST(PvdSeries, StaysValidXmlAfterEveryAppend) {
  ScratchDir dir;
  PvdSeries series(dir / "series.pvd");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "frames"));
  if (have_python()) {
    EXPECT_EQ(python_count_datasets(series.path()), 0);
  }
  for (int k = 1; k <= 3; ++k) {
    const std::int64_t step = 1000 * k;
    EXPECT_EQ(series.frame_path(step), dir.path() / ("frames/frame_00" + std::to_string(step) + ".vtu"));
    series.append(step, 1e-9 * k);
    if (have_python()) {
      EXPECT_EQ(python_count_datasets(series.path()), k);
    }
    const std::string text = read_file(series.path());
    EXPECT_NE(text.find("file=\"frames/frame_00" + std::to_string(step) + ".vtu\""), std::string::npos) << text;
  }
  EXPECT_EQ(list_dir(dir.path()), (std::set<std::string>{"frames", "series.pvd"}));
}

TEST(PvdSeries, ReopenKeepsEarlierEntriesWithExactTimesAndDropsLaterOnes) {
  ScratchDir dir;
  const auto path = dir / "series.pvd";
  std::vector<double> times;
  {
    PvdSeries series(path);
    for (int k = 0; k < 5; ++k) {
      times.push_back(0.1 * k + 1.0 / 3.0);  // not exactly representable in few digits
      series.append(500 * k, times.back());
    }
  }
  const PvdSeries reopened = PvdSeries::reopen(path, 1200);
  ASSERT_EQ(reopened.entries().size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(reopened.entries()[k].step, 500 * k);
    EXPECT_TRUE(same_bits(reopened.entries()[k].time_s, times[k]));
    EXPECT_EQ(reopened.entries()[k].file, pvd_frame_relative_path(500 * k));
  }
  if (have_python()) {
    EXPECT_EQ(python_count_datasets(path), 3);
  }

  PvdSeries continued = PvdSeries::reopen(path, 1000);
  continued.append(1500, 0.75);
  ASSERT_EQ(continued.entries().size(), 4u);
  if (have_python()) {
    EXPECT_EQ(python_count_datasets(path), 4);
  }
  EXPECT_THROW(continued.append(1400, 0.8), std::invalid_argument);
  EXPECT_EQ(list_dir(dir.path()), (std::set<std::string>{"frames", "series.pvd"}));
}

TEST(PvdSeries, ReopenOfMissingFileStartsEmptyAndOfForeignFileThrows) {
  ScratchDir dir;
  EXPECT_TRUE(PvdSeries::reopen(dir / "series.pvd", 100).entries().empty());
  std::ofstream(dir / "other.pvd") << "<VTKFile type=\"Collection\"><Collection>"
                                      "<DataSet timestep=\"0\" file=\"a.vtu\"/></Collection></VTKFile>";
  EXPECT_THROW(PvdSeries::reopen(dir / "other.pvd", 100), std::runtime_error);
}

}  // namespace
}  // namespace demcp
