// SPDX-License-Identifier: MIT
// No user text ever reaches a shell: a run's name, its --out, its config's path and
// output.reference_curve, and `demcp map --out`, holding quotes, `;`, `$( )`, backticks, spaces and
// (in paths) newlines, are taken literally: none of the commands hidden in them runs, and the
// outputs land in the folders so named (the plot too, which proves the paths reached the plotting
// script intact).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/spawn.hpp"
#include "demcp/util/locations.hpp"

namespace fs = std::filesystem;
using demcp::test::Result;
using demcp::test::run_argv;

using demcp::test::source_dir;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = demcp::test::scratch_dir("noshell_" + name);
  fs::create_directories(dir / "work");
  return dir;
}

// Text that runs `touch PWNED_<tag>N` (N = 1..4) in the working folder when pasted into a shell
// command line unquoted, in single quotes or in double quotes; a path may also hold a newline.
std::string payload(const std::string& tag, bool newline) {
  return "it's \"q\" $(touch PWNED_" + tag + "1) `touch PWNED_" + tag + "2`; touch PWNED_" + tag + "3 #" +
         (newline ? "\n; touch PWNED_" + tag + "4 '\"" : std::string(" '\""));
}

// Every file or folder under `dir` whose name starts with PWNED: what a hidden command created.
std::vector<std::string> planted_by_a_shell(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind("PWNED", 0) == 0) found.push_back(e.path().string());
  return found;
}

// YAML double-quoted scalar of `s`.
std::string yaml_quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') q += "\\n";
    else q += c;
  }
  return q + "\"";
}

bool have_matplotlib() { return demcp::python_plot_problem(demcp::python_interpreter()).empty(); }


const std::vector<std::string> tiny_run = {"--quiet", "--max-steps", "2"};

}  // namespace

TEST(NoShell, RunTakesItsNameOutConfigAndReferencePathsLiterally) {
  const fs::path d = scratch("run");
  const fs::path work = d / "work";
  // The config and the reference curve in folders whose names carry commands too.
  const fs::path cfg_dir = work / payload("cfgdir", true);
  fs::create_directories(cfg_dir);
  const fs::path reference = cfg_dir / (payload("ref", true) + ".csv");
  fs::copy_file(source_dir() / "data" / "nimonic75_600C_estimate.csv", reference);
  const std::string name = payload("name", false);  // a name holds no newline (control characters are refused)
  const fs::path cfg = cfg_dir / (payload("cfg", true) + ".yaml");
  std::ofstream(cfg) << "name: " << yaml_quoted(name) << "\n"
                     << "specimen: {shape: cylinder, gauge_diameter: 3.0e-3, gauge_length: 6.0e-3}\n"
                     << "output:\n  vtk: false\n  reference_curve: " << yaml_quoted(reference.filename().string()) << "\n";

  std::vector<std::string> by_name = {demcp::test::demcp_binary(), "run", cfg.string()};
  by_name.insert(by_name.end(), tiny_run.begin(), tiny_run.end());
  const Result r1 = run_argv(by_name, work);
  EXPECT_EQ(r1.code, 0) << r1.output;

  const fs::path out = work / payload("out", true);
  std::vector<std::string> by_out = by_name;
  by_out.insert(by_out.end(), {"--out", out.string()});
  const Result r2 = run_argv(by_out, work);
  EXPECT_EQ(r2.code, 0) << r2.output;

  EXPECT_EQ(planted_by_a_shell(d), std::vector<std::string>{});
  const bool plots = have_matplotlib();
  for (const fs::path& dir : {work / "results" / name, out}) {
    EXPECT_TRUE(fs::exists(dir / "summary.json")) << dir;
    EXPECT_TRUE(fs::exists(dir / "stress_strain.csv")) << dir;
    if (plots) {
      EXPECT_TRUE(fs::exists(dir / "stress_strain.png")) << dir << " (the plot, with the reference curve)";
    }
  }
  fs::remove_all(d);
}

TEST(NoShell, MapTakesItsOutFolderLiterally) {
  const fs::path d = scratch("map");
  const fs::path out = d / "work" / payload("map", true);
  // A small probe cell (the domain itself is not checked here).
  const Result r = run_argv({demcp::test::demcp_binary(), "map", "--set", "elastic.cell_elements=200", "--set",
                             "elastic.relax_tolerance=1e-5", "--out", out.string()},
                            d / "work");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(planted_by_a_shell(d), std::vector<std::string>{});
  EXPECT_TRUE(fs::exists(out / "domain.csv"));
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "domain.png"));
  }
  fs::remove_all(d);
}
