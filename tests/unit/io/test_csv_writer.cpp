// SPDX-License-Identifier: MIT
// The curve file: every double reads back to the same bits, rows are whole lines, and a restart cuts
// the file back to its checkpoint step before appending.
#include "demcp/io/csv_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::list_dir;
using test::read_file;
using test::ScratchDir;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (std::size_t end = s.find(sep); end != std::string::npos; begin = end + 1, end = s.find(sep, begin))
    out.push_back(s.substr(begin, end - begin));
  out.push_back(s.substr(begin));
  return out;
}

// Data rows of the file (header excluded), each as its fields parsed with strtod.
std::vector<std::vector<double>> parse_rows(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  EXPECT_EQ(text.back(), '\n');
  auto lines = split(text.substr(0, text.size() - 1), '\n');
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const auto& field : split(lines[i], ',')) {
      char* end = nullptr;
      row.push_back(std::strtod(field.c_str(), &end));
      EXPECT_EQ(*end, '\0') << field;
    }
    rows.push_back(row);
  }
  return rows;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const std::vector<std::string> columns{"step", "strain", "stress_Pa"};

TEST(CsvWriter, EveryDoubleRoundTripsToTheSameBits) {
  ScratchDir dir;
  const auto path = dir / "stress_strain.csv";
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> specials{std::numbers::pi, 1.0 / 3.0, 0.1 + 0.2, -0.0, DBL_MAX, -DBL_MAX, DBL_MIN,
                               std::numeric_limits<double>::denorm_min(), 1e-310, inf, -inf, 123456789012345678.0};
  std::mt19937_64 rng(2024);
  std::vector<std::vector<double>> written;
  {
    CsvWriter csv(path, columns);
    for (std::size_t i = 0; i < specials.size(); ++i) written.push_back({double(i), specials[i], -specials[i]});
    // Random bit patterns cover every exponent; NaNs are checked separately (their payload is not kept).
    while (written.size() < 2000) {
      std::uint64_t bits = rng();
      double x;
      std::memcpy(&x, &bits, sizeof x);
      if (std::isnan(x)) continue;
      written.push_back({double(written.size()), x, x * 0.5});
    }
    for (const auto& r : written) csv.row(r.data());
  }
  EXPECT_EQ(read_file(path).substr(0, 23), "step,strain,stress_Pa\n0");
  const auto rows = parse_rows(path);
  ASSERT_EQ(rows.size(), written.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t c = 0; c < columns.size(); ++c)
      ASSERT_TRUE(same_bits(rows[i][c], written[i][c])) << "row " << i << " column " << c << ": " << written[i][c];
}

TEST(CsvWriter, NanIsWrittenAndReadBackAsNan) {
  ScratchDir dir;
  const auto path = dir / "c.csv";
  {
    CsvWriter csv(path, columns);
    const double r[] = {1, std::numeric_limits<double>::quiet_NaN(), 2};
    csv.row(r);
  }
  const auto rows = parse_rows(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(std::isnan(rows[0][1]));
  EXPECT_EQ(rows[0][2], 2.0);
}

TEST(CsvWriter, EachRowIsOnDiskAsAWholeLineBeforeTheNext) {
  ScratchDir dir;
  const auto path = dir / "c.csv";
  CsvWriter csv(path, columns);
  for (int i = 0; i < 5; ++i) {
    const double r[] = {double(i), 1e-3 * i, 2e8 * i};
    csv.row(r);
    // Read while the writer is still open: no user-space buffering holds a row back.
    const std::string text = read_file(path);
    EXPECT_EQ(text.back(), '\n');
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), i + 2);
  }
}

TEST(CsvWriter, RestartTruncatesAfterStepThenAppends) {
  ScratchDir dir;
  const auto path = dir / "stress_strain.csv";
  {
    CsvWriter csv(path, columns);
    for (int k = 0; k <= 5; ++k) {
      const double r[] = {100.0 * k, 1e-4 * k, 1.9e7 * k};
      csv.row(r);
    }
  }
  {
    CsvWriter csv = CsvWriter::reopen(path, columns, 250);
    const double r[] = {300, 0.5, 0.25};
    csv.row(r);
  }
  const auto rows = parse_rows(path);
  ASSERT_EQ(rows.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(rows[k][0], 100.0 * k);
    EXPECT_TRUE(same_bits(rows[k][1], 1e-4 * k));
    EXPECT_TRUE(same_bits(rows[k][2], 1.9e7 * k));
  }
  EXPECT_EQ(rows[3], (std::vector<double>{300, 0.5, 0.25}));
  EXPECT_EQ(list_dir(dir.path()), std::set<std::string>{"stress_strain.csv"});
}

TEST(CsvWriter, TruncationKeepsTheRowAtTheStepItselfAndDropsATornLastLine) {
  ScratchDir dir;
  const auto path = dir / "c.csv";
  {
    CsvWriter csv(path, {"time_s", "step", "x"});
    for (int k = 0; k < 4; ++k) {
      const double r[] = {0.5 * k, 10.0 * k, -1.0 * k};
      csv.row(r);
    }
  }
  std::ofstream(path, std::ios::app) << "2,40,-4.00000";  // a row cut short by a full disk
  truncate_csv_after_step(path, 20);
  EXPECT_EQ(read_file(path), "time_s,step,x\n0,0,-0\n0.5,10,-1\n1,20,-2\n");
  truncate_csv_after_step(path, 1000);
  EXPECT_EQ(read_file(path), "time_s,step,x\n0,0,-0\n0.5,10,-1\n1,20,-2\n");
}

TEST(CsvWriter, ReopenWithOtherColumnsThrowsAndLeavesFileUntouched) {
  ScratchDir dir;
  const auto path = dir / "c.csv";
  {
    CsvWriter csv(path, columns);
    const double r[] = {5, 6, 7};
    csv.row(r);
  }
  const std::string before = read_file(path);
  EXPECT_THROW(CsvWriter::reopen(path, {"step", "strain"}, 0), std::runtime_error);
  EXPECT_EQ(read_file(path), before);
  EXPECT_THROW(CsvWriter::reopen(dir / "missing.csv", columns, 0), std::runtime_error);
}

TEST(CsvWriter, RejectsColumnNamesThatWouldSplitTheHeader) {
  ScratchDir dir;
  EXPECT_THROW(CsvWriter(dir / "c.csv", {"step", "stress,Pa"}), std::invalid_argument);
  EXPECT_THROW(truncate_csv_after_step(dir / "none.csv", 0), std::runtime_error);
}

}  // namespace
}  // namespace demcp
