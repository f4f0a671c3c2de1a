// SPDX-License-Identifier: MIT
// The command line as a user meets it (INTERFACE.md): bad input gives exit 2 and names the key;
// the built-in default equals examples/default.yaml; the same seed gives the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "demcp/config/config.hpp"

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  const std::string cmd = std::string(exe) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("demcp_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path source_dir() { return std::getenv("DEMCP_SOURCE_DIR"); }
}  // namespace

TEST(Cli, UnknownKeyIsExitTwoNamingFileLineAndKey) {
  const fs::path d = scratch("unknown");
  const fs::path cfg = write(d, "bad.yaml", "bonds:\n  modulsu: 1e9\n");
  const Result r = run("run " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:2:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bonds.modulsu"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bonds.modulus"), std::string::npos) << r.output;  // the suggestion
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Cli, WrongTypeIsExitTwo) {
  const fs::path d = scratch("type");
  const fs::path cfg = write(d, "bad.yaml", "loading:\n  velocity: fast\n");
  const Result r = run("run " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("loading.velocity"), std::string::npos) << r.output;
}

TEST(Cli, NegativeRadiusIsExitTwo) {
  const fs::path d = scratch("radius");
  const Result r = run("run --set packing.radius_min=-1e-4 --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("packing.radius_min"), std::string::npos) << r.output;
}

TEST(Cli, MissingPackingFileIsExitTwo) {
  const fs::path d = scratch("file");
  const Result r = run("run --set packing.type=file --set packing.file=" + (d / "nowhere.txt").string() +
                       " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("packing.file"), std::string::npos) << r.output;
}

TEST(Cli, ExistingOutputFolderIsNeverOverwritten) {
  const fs::path d = scratch("exists");
  write(d, "keep.txt", "earlier run");
  const Result r = run("run --max-steps 1 --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(read(d / "keep.txt"), "earlier run");
}

TEST(Cli, BuiltInDefaultIsExamplesDefaultYaml) {
  const demcp::Config builtin = demcp::default_config({});
  const demcp::Config file = demcp::load_config((source_dir() / "examples" / "default.yaml").string(), {});
  EXPECT_EQ(demcp::config_hash(builtin), demcp::config_hash(file));
}

TEST(Cli, SameSeedSameBitsOnOneAndTwoThreads) {
  // A cylinder of about 6 000 elements (above the size where the loops go parallel), 300 steps.
  const fs::path d = scratch("threads");
  const std::string common =
      " --quiet --max-steps 300 --set specimen.shape=cylinder --set specimen.gauge_diameter=6e-3"
      " --set specimen.gauge_length=12e-3 --set output.record_every=20 --set output.vtk=false --set output.plot=false";
  const Result one = run("run" + common + " --threads 1 --out " + (d / "t1").string());
  const Result two = run("run" + common + " --threads 2 --out " + (d / "t2").string());
  ASSERT_EQ(one.code, 0) << one.output;
  ASSERT_EQ(two.code, 0) << two.output;
  const std::string a = read(d / "t1" / "stress_strain.csv"), b = read(d / "t2" / "stress_strain.csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 10);
  EXPECT_EQ(a, b);
  // Large enough that the loops really run on two threads (they go parallel above 4 096 items).
  const std::string summary = read(d / "t2" / "summary.json");
  const auto at = summary.find("\"n_elements\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stol(summary.substr(at + 14)), 4096);
  EXPECT_NE(summary.find("\"threads\": 2"), std::string::npos);
}
