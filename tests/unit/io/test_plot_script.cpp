// SPDX-License-Identifier: MIT
// scripts/plot_stress_strain.py end to end: a PNG from a run folder (with a reference band and an
// overlay), exit code 2 for a missing or incomplete CSV, and no temporary file left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>

#include "demcp/util/locations.hpp"
#include "io_test_util.hpp"

namespace demcp {
namespace {

using test::list_dir;
using test::read_file;
using test::ScratchDir;

std::filesystem::path script() {
  const char* env = std::getenv("DEMCP_SOURCE_DIR");
  return std::filesystem::path(env != nullptr ? env : DEMCP_SOURCE_DIR_DEFAULT) / "scripts/plot_stress_strain.py";
}

// The path in single quotes for the shell (built by appending: g++ 12 warns falsely on "'" + s + "'").
std::string quoted(const std::filesystem::path& path) {
  std::string s(1, '\'');
  s += path.string();
  s += '\'';
  return s;
}

// Exit code of a shell command, or -1 if it did not exit normally.
int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int plot(const std::string& args, const std::filesystem::path& log) {
  std::string cmd = python_interpreter() + " ";
  cmd += quoted(script());
  cmd += ' ';
  cmd += args;
  cmd += " > ";
  cmd += quoted(log);
  cmd += " 2>&1";
  return run(cmd);
}

void skip_without_matplotlib() {
  if (const std::string problem = python_plot_problem(python_interpreter()); !problem.empty()) GTEST_SKIP() << problem;
}

// A linear-elastic curve, stress = E * strain, with grip strain 20 % larger (compliant grips).
void write_run(const std::filesystem::path& dir, double youngs_Pa) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "stress_strain.csv");
  csv << "step,time_s,strain,grip_strain,stress_Pa,bonds_intact\n";
  for (int k = 0; k <= 20; ++k) {
    const double strain = 1e-4 * k;
    csv << 100 * k << ',' << 1e-6 * k << ',' << strain << ',' << 1.2 * strain << ',' << youngs_Pa * strain
        << ",1000\n";
  }
}

bool is_png(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  // PNG signature, then the IHDR chunk with a non-zero width and height (PNG spec, section 5 and 11.2.2).
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return false;
  const auto u32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(bytes[at])) << 24) | (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) | std::uint32_t(std::uint8_t(bytes[at + 3]));
  };
  return u32(16) > 0 && u32(20) > 0;
}

TEST(PlotScript, WritesPngWithReferenceBandAndOverlay) {
  skip_without_matplotlib();
  ScratchDir dir;
  write_run(dir / "run_a", 200e9);
  write_run(dir / "run_b", 150e9);
  {
    std::ofstream ref(dir / "ref.csv");
    ref << "# an engineering estimate\nstrain,stress_MPa,band_low_MPa,band_high_MPa\n0,0,0,0\n0.001,200,180,220\n";
  }
  const auto out = dir / "curve.png";
  std::string args = quoted(dir / "run_a");
  args += ' ';
  args += quoted(dir / "run_b");
  args += " --label A --label B --reference ";
  args += quoted(dir / "ref.csv");
  args += " --reference-label 'Nimonic 75 600 C' -o ";
  args += quoted(out);
  ASSERT_EQ(plot(args, dir / "log.txt"), 0) << read_file(dir / "log.txt");
  EXPECT_TRUE(is_png(out));
  EXPECT_EQ(list_dir(dir.path()), (std::set<std::string>{"curve.png", "log.txt", "ref.csv", "run_a", "run_b"}));
}

TEST(PlotScript, DefaultOutputIsInTheRunFolder) {
  skip_without_matplotlib();
  ScratchDir dir;
  write_run(dir / "run", 200e9);
  ASSERT_EQ(plot(quoted(dir / "run"), dir / "log.txt"), 0) << read_file(dir / "log.txt");
  EXPECT_TRUE(is_png(dir / "run" / "stress_strain.png"));
}

TEST(PlotScript, ZoomAndNoGripOptionsAreAccepted) {
  skip_without_matplotlib();
  ScratchDir dir;
  write_run(dir / "run", 200e9);
  std::string args = quoted(dir / "run");
  args += " --xmax 0.001 --no-grip -o ";
  args += quoted(dir / "zoom.png");
  ASSERT_EQ(plot(args, dir / "log.txt"), 0) << read_file(dir / "log.txt");
  EXPECT_TRUE(is_png(dir / "zoom.png"));
  EXPECT_EQ(plot(quoted(dir / "run") + " --xmax nothing", dir / "log.txt"), 2);
}

TEST(PlotScript, MissingCsvOrColumnExitsWithTwoAndAMessage) {
  skip_without_matplotlib();
  ScratchDir dir;
  EXPECT_EQ(plot(quoted(dir / "nothing_here"), dir / "log.txt"), 2);
  EXPECT_NE(read_file(dir / "log.txt").find("stress_strain.csv"), std::string::npos) << read_file(dir / "log.txt");
  std::filesystem::create_directories(dir / "bad");
  std::ofstream(dir / "bad" / "stress_strain.csv") << "step,strain,grip_strain\n0,0,0\n";
  EXPECT_EQ(plot(quoted(dir / "bad"), dir / "log.txt"), 2);
  EXPECT_NE(read_file(dir / "log.txt").find("stress_Pa"), std::string::npos) << read_file(dir / "log.txt");
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "stress_strain.png"));
}

}  // namespace
}  // namespace demcp
