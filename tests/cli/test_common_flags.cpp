// SPDX-License-Identifier: MIT
// One command-line convention: every command that computes takes --threads and --quiet, and CONFIG,
// --out and --set where it reads a configuration, with one meaning; the long ones (elastic, fit, map)
// report progress unless --quiet, on stderr; the bits do not depend on --threads. And the Python
// interpreter for the plots: DEMCP_PYTHON chooses it, and one without numpy and matplotlib is named
// with what it lacks, the run succeeding without its picture.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cli.hpp"
#include "demcp/util/locations.hpp"

namespace fs = std::filesystem;
using demcp::test::Result;
using demcp::test::run_demcp;
using demcp::test::run_shell;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool has(const Result& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

// A small cell, so that a probe takes a fraction of a second, and a small specimen (about 1 700 elements).
const std::string small_cell = " --set elastic.cell_elements=300 --set elastic.relax_tolerance=1e-6";
const std::string small_run =
    " --max-steps 20 --set specimen.shape=cylinder --set specimen.gauge_diameter=3e-3 --set specimen.gauge_length=6e-3";

TEST(CommonFlags, EveryComputingCommandTakesThemAndQuietSilencesTheProgress) {
  const fs::path d = demcp::test::scratch_dir("common_flags");
  const std::string common = " --threads 1 --quiet";
  // run: frames at steps 0 and 20 for fields below.
  Result r = run_demcp("run" + common + small_run + " --set output.vtk_every=20 --set output.plot=false --out " +
                       (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "run" / "stress_strain.csv"));
  EXPECT_EQ(r.output, "");
  r = run_demcp("bench" + common + " --elements 600 --steps 5 --out " + (d / "bench").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(read(d / "bench" / "bench.json").find("particle_steps_per_s"), std::string::npos);
  const std::string material = " --material cu";
  for (const std::string cmd : {"elastic", "fit", "map"}) {
    const std::string args = cmd + common + small_cell + (cmd == "map" ? "" : material) + " --out " + (d / cmd).string();
    r = run_demcp(args + " --set output.plot=false");
    ASSERT_EQ(r.code, 0) << cmd << ": " << r.output;
    // Only the result line(s) on stdout and the plot's note (map, when Python cannot draw it).
    EXPECT_FALSE(has(r, cmd + ": ")) << cmd << " printed progress under --quiet: " << r.output;
  }
  EXPECT_TRUE(fs::exists(d / "elastic" / "stiffness.json"));
  EXPECT_TRUE(fs::exists(d / "fit" / "fit.json"));
  EXPECT_TRUE(fs::exists(d / "map" / "domain.csv"));
  const fs::path frames = d / "run" / "vtk" / "frames";
  r = run_demcp("fields" + common + " " + (frames / "frame_000000.vtu").string() + " " +
                (frames / "frame_000020.vtu").string() + " --out " + (d / "fields.vtu").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "fields.vtu"));
  fs::remove_all(d);
}

const char* demcp_binary() { return std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY; }

// stderr only: stdout goes to /dev/null.
Result run_stderr(const std::string& args) {
  return run_shell(std::string("(") + demcp_binary() + " " + args + " 2>&1 > /dev/null)");
}

TEST(CommonFlags, LongCommandsReportProgressOnStderr) {
  const fs::path d = demcp::test::scratch_dir("progress");
  Result r = run_stderr("elastic" + small_cell + " --out " + (d / "e").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "elastic: assembling the cell")) << r.output;
  EXPECT_TRUE(has(r, "elastic: probing")) << r.output;
  EXPECT_FALSE(has(r, "C11 ")) << r.output;  // the result is on stdout
  r = run_stderr("fit --material cu" + small_cell + " --out " + (d / "f").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "fit: probe 1 of at most 4")) << r.output;
  fs::remove_all(d);
}

// The default cell (1 200 elements) is small enough that the probe's six strain components, not the
// loops inside each, share the threads; each component writes its own column: the same bits.
TEST(CommonFlags, ElasticGivesTheSameBitsOnOneAndTwoThreads) {
  const fs::path d = demcp::test::scratch_dir("elastic_threads");
  for (const char* n : {"1", "2"}) {
    const Result r = run_demcp(std::string("elastic --quiet --threads ") + n + " --out " + (d / n).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const std::string one = read(d / "1" / "stiffness.json");
  EXPECT_NE(one.find("C11_Pa"), std::string::npos);
  EXPECT_EQ(one, read(d / "2" / "stiffness.json"));
  fs::remove_all(d);
}

TEST(PythonInterpreter, OneWithoutNumpyIsNamedWithWhatItLacksAndTheRunSucceeds) {
  const std::string python = demcp::python_interpreter();
  if (python.empty()) GTEST_SKIP() << "no Python interpreter";
  const fs::path d = demcp::test::scratch_dir("python");
  // The same interpreter without its site packages (-S), where Debian installs numpy and matplotlib.
  const fs::path bare = demcp::test::write_text(d, "bare_python", "#!/bin/sh\nexec '" + python + "' -S \"$@\"\n");
  fs::permissions(bare, fs::perms::owner_all);
  if (run_shell(bare.string() + " -c 'import numpy'").code == 0 || run_shell(python + " -c 'import numpy, matplotlib'").code != 0)
    GTEST_SKIP() << python << " needs numpy and matplotlib in its site packages for this test";
  const std::string exe = demcp_binary();
  const Result r = run_shell("DEMCP_PYTHON='" + bare.string() + "' " + exe + " run" + small_run + " --out " +
                             (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "run" / "stress_strain.csv"));
  EXPECT_FALSE(fs::exists(d / "run" / "stress_strain.png"));
  EXPECT_TRUE(has(r, "stress_strain.png not written: the Python interpreter " + bare.string() +
                         " has no numpy and matplotlib")) << r.output;
  // The interpreter that has them draws the picture: DEMCP_PYTHON is the one used.
  const Result full = run_shell("DEMCP_PYTHON='" + python + "' " + exe + " run --quiet" + small_run + " --out " +
                                (d / "run2").string());
  ASSERT_EQ(full.code, 0) << full.output;
  EXPECT_TRUE(fs::exists(d / "run2" / "stress_strain.png"));
  fs::remove_all(d);
}

}  // namespace
