// SPDX-License-Identifier: MIT
// Unload-reload (loading.unload_at, loading.unload_to) through `demcp run`: bad lists and fractions
// are refused with the file, line, column and key before any work (exit 2, no output folder), and a
// run stopped while its grips are turning, unloading or reloading resumes to the bits of the run
// that was never stopped.
#include <gtest/gtest.h>

#include <algorithm>

#include "../support/cli.hpp"
#include "run_files.hpp"

namespace fs = std::filesystem;
using demcp::test::file_text;
using demcp::test::json_file;
using demcp::test::run_demcp;
using demcp::test::small_run;

namespace {

bool has(const demcp::test::Result& r, const std::string& part) { return r.output.find(part) != std::string::npos; }

nlohmann::json summary_without_timing(const fs::path& dir) {
  nlohmann::json j = json_file(dir / "summary.json");
  for (const char* key : {"wall_s", "loop_wall_s", "particle_steps_per_s", "threads"}) j.erase(key);
  return j;
}

}  // namespace

TEST(UnloadReload, BadStrainsAndFractionsAreRefusedNamingWhereTheyWereSet) {
  const fs::path d = demcp::test::scratch_dir("unload_refusals");
  struct Case {
    std::string name, yaml, where, what;
  };
  const std::vector<Case> cases = {
      {"unsorted", "loading:\n  unload_at: [0.02, 0.01]\n", ":2:3: key 'loading.unload_at'", "not above element 1"},
      {"limit", "loading:\n  max_strain: 0.05\n  unload_at: [0.01, 0.05]\n", ":3:3: key 'loading.unload_at'",
       "not below loading.max_strain"},
      {"negative", "loading:\n  unload_at: [0.01, -0.02]\n", ":2:3: key 'loading.unload_at'", "out of range"},
      {"scalar", "loading:\n  unload_at: 0.01\n", ":2:3: key 'loading.unload_at'", "where a list is expected"},
      {"one", "loading:\n  unload_to: 1\n", ":2:3: key 'loading.unload_to'", "out of range"},
      {"zero", "loading:\n  unload_to: 0\n", ":2:3: key 'loading.unload_to'", "out of range"},
  };
  for (const Case& c : cases) {
    const fs::path file = demcp::test::write_text(d, c.name + ".yaml", c.yaml);
    const auto r = run_demcp("run " + file.string() + small_run + " --out " + (d / c.name).string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.output;
    EXPECT_TRUE(has(r, c.name + ".yaml" + c.where) && has(r, c.what)) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(d / c.name)) << c.name;
  }
  const auto r = run_demcp("run" + small_run + " --set loading.unload_at=[0.02,0.01] --out " + (d / "set").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "--set loading.unload_at=[0.02,0.01]: key 'loading.unload_at'")) << r.output;
}

TEST(UnloadReload, AStopMidUnloadResumesToTheUninterruptedRunsBits) {
  // At 5 m/s the small cylinder passes 0.002 at about step 200; the grips turn back, the stress has
  // fallen to a tenth at about step 540, and the strain of the turn is regained at about step 900.
  const fs::path d = demcp::test::scratch_dir("unload_resume");
  const std::string unload = small_run + " --set loading.unload_at=[0.002] --set loading.unload_to=0.1";
  const auto whole = run_demcp("run" + unload + " --max-steps 1000 --out " + (d / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  const nlohmann::json state = json_file(d / "whole" / "summary.json");
  ASSERT_EQ(state["unloading_moduli_Pa"].size(), 1u) << state.dump();
  // The branch is found: the stress fell with the strain (a positive slope).
  EXPECT_GT(state["unloading_moduli_Pa"][0].get<double>(), 0.0);
  // 250: turning back, off the record schedule; 420: unloading, on it; 700: reloading.
  for (int stop : {250, 420, 700}) {
    const fs::path parts = d / ("parts" + std::to_string(stop));
    const auto first = run_demcp("run" + unload + " --max-steps " + std::to_string(stop) + " --out " + parts.string());
    ASSERT_EQ(first.code, 0) << first.output;
    // On two threads: the same bits on any thread count.
    const auto rest = run_demcp("run --quiet --threads 2 --resume " + parts.string() + " --max-steps 1000");
    ASSERT_EQ(rest.code, 0) << rest.output;
    EXPECT_EQ(file_text(d / "whole" / "stress_strain.csv"), file_text(parts / "stress_strain.csv")) << stop;
    EXPECT_EQ(file_text(d / "whole" / "vtk" / "series.pvd"), file_text(parts / "vtk" / "series.pvd")) << stop;
    EXPECT_EQ(summary_without_timing(d / "whole"), summary_without_timing(parts)) << stop;
    const std::string ckpt = "checkpoint/checkpoint_000000001000.bin";
    EXPECT_TRUE(file_text(d / "whole" / ckpt) == file_text(parts / ckpt)) << stop;  // not printed: binary
  }
}
