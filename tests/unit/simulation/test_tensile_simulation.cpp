// SPDX-License-Identifier: MIT
// A tensile run stepped from outside (TensileSimulation, TensileDriver) writes the bits of the same
// run taken in one go: stepping in chunks, reading the latest record and the summary, and writing a
// checkpoint between chunks change nothing in stress_strain.csv, the frames or summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "demcp/simulation/tensile_simulation.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

nlohmann::json summary_without_timing(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(file_text(dir / "summary.json"));
  for (const char* key : {"wall_s", "loop_wall_s", "particle_steps_per_s"}) j.erase(key);
  return j;
}

TEST(TensileSimulation, SteppedInChunksIsTheRunInOneGo) {
  const fs::path d = fs::temp_directory_path() / ("demcp_stepped_" + std::to_string(getpid()));
  fs::remove_all(d);
  // The small cylinder with an unload-reload, so that chunks end while the grips turn.
  const Config config = default_config({"specimen.shape=cylinder", "specimen.gauge_diameter=3e-3",
                                        "specimen.gauge_length=6e-3", "output.record_every=20",
                                        "output.vtk_every=100", "output.plot=false", "loading.unload_at=[0.002]"});
  RunOptions opt;
  opt.out_dir = d / "whole";
  opt.quiet = true;
  opt.max_steps = 600;
  opt.threads = 1;
  run_tensile_test(config, opt);

  opt.out_dir = d / "stepped";
  const auto sim = TensileSimulation::start(config, opt);
  TensileDriver& run = sim->driver();
  EXPECT_EQ(run.record().step, 0.0);
  std::uint64_t taken = 0;
  while (!run.done()) {
    taken += run.step(37);
    const std::uint64_t now = sim->system().step;
    EXPECT_EQ(taken, now);
    // The latest record is the last one on the schedule.
    EXPECT_EQ(run.record().step, static_cast<double>(now - now % 20));
    EXPECT_EQ(run.summary()["steps"], now);
    if (now == 37 * 8) run.checkpoint();
  }
  EXPECT_EQ(taken, 600u);
  EXPECT_TRUE(fs::exists(d / "stepped" / "checkpoint" / "checkpoint_000000000296.bin"));
  run.finish();
  EXPECT_EQ(file_text(d / "whole" / "stress_strain.csv"), file_text(d / "stepped" / "stress_strain.csv"));
  EXPECT_EQ(file_text(d / "whole" / "vtk" / "series.pvd"), file_text(d / "stepped" / "vtk" / "series.pvd"));
  EXPECT_EQ(summary_without_timing(d / "whole"), summary_without_timing(d / "stepped"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace demcp
