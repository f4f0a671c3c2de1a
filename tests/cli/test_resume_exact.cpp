// SPDX-License-Identifier: MIT
// `demcp run --resume` against a run that was never interrupted: exact for a stop at any step (on or
// off the record and frame schedules), idempotent when there is nothing left to do, refused for a
// complete run and for a folder whose CSV does not belong to its checkpoints.
#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include "run_files.hpp"

namespace fs = std::filesystem;
using demcp::test::file_text;
using demcp::test::folder_bytes;
using demcp::test::json_file;
using demcp::test::run_demcp;
using demcp::test::small_run;

namespace {

// summary.json without what depends on the machine's speed.
nlohmann::json summary_without_timing(const fs::path& dir) {
  nlohmann::json j = json_file(dir / "summary.json");
  for (const char* key : {"wall_s", "loop_wall_s", "particle_steps_per_s"}) j.erase(key);
  return j;
}

std::vector<std::string> frame_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(dir / "vtk" / "frames")) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(ResumeExact, AStopAtAnyStepResumesToTheUninterruptedRunsFiles) {
  // Records every 20 steps and frames every 100: 150 is off both schedules, 160 only off the frames'.
  const fs::path d = demcp::test::scratch_dir("resume_any_step");
  const auto whole = run_demcp("run" + small_run + " --max-steps 400 --out " + (d / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  for (int stop : {150, 160}) {
    const fs::path parts = d / ("parts" + std::to_string(stop));
    const auto first = run_demcp("run" + small_run + " --max-steps " + std::to_string(stop) + " --out " + parts.string());
    ASSERT_EQ(first.code, 0) << first.output;
    const auto rest = run_demcp("run --quiet --threads 1 --resume " + parts.string() + " --max-steps 400");
    ASSERT_EQ(rest.code, 0) << rest.output;
    EXPECT_EQ(file_text(d / "whole" / "stress_strain.csv"), file_text(parts / "stress_strain.csv")) << stop;
    EXPECT_EQ(file_text(d / "whole" / "vtk" / "series.pvd"), file_text(parts / "vtk" / "series.pvd")) << stop;
    EXPECT_EQ(frame_files(d / "whole"), frame_files(parts)) << stop;
    // Every summary figure, Young's modulus and the run checks included, to the bit.
    EXPECT_EQ(summary_without_timing(d / "whole"), summary_without_timing(parts)) << stop;
    const std::string ckpt = "checkpoint/checkpoint_000000000400.bin";
    EXPECT_EQ(file_text(d / "whole" / ckpt), file_text(parts / ckpt)) << stop;
  }
}

TEST(ResumeExact, AResumeWithNothingLeftToDoChangesNothing) {
  const fs::path d = demcp::test::scratch_dir("resume_idempotent");
  const fs::path run = d / "run";
  const auto first = run_demcp("run" + small_run + " --max-steps 150 --out " + run.string());
  ASSERT_EQ(first.code, 0) << first.output;
  const auto before = folder_bytes(run);
  for (const char* limit : {"150", "100", "150"}) {
    const auto again = run_demcp("run --quiet --resume " + run.string() + " --max-steps " + limit);
    EXPECT_EQ(again.code, 0) << again.output;
    EXPECT_NE(again.output.find("nothing to do"), std::string::npos) << again.output;
    EXPECT_EQ(folder_bytes(run), before) << "--max-steps " << limit;
  }
}

TEST(ResumeExact, ACompleteRunIsRefusedAndLeftAsItIs) {
  const fs::path d = demcp::test::scratch_dir("resume_complete");
  // One run fractures, one reaches loading.max_strain.
  for (const std::string& how : {std::string(""), std::string(" --set loading.max_strain=2e-4")}) {
    const fs::path run = d / (how.empty() ? "fractured" : "strain_limit");
    const auto first = run_demcp("run" + small_run + how + " --out " + run.string());
    ASSERT_EQ(first.code, 0) << first.output;
    const std::string reason = json_file(run / "summary.json")["stop_reason"];
    EXPECT_EQ(reason, how.empty() ? "fractured" : "strain_limit");
    const auto before = folder_bytes(run);
    const auto again = run_demcp("run --quiet --resume " + run.string() + " --max-steps 100000");
    EXPECT_EQ(again.code, 2) << again.output;
    EXPECT_NE(again.output.find("the run is complete (" + reason), std::string::npos) << again.output;
    EXPECT_EQ(folder_bytes(run), before) << run;
  }
}

TEST(ResumeExact, AFolderMixingTwoRunsIsRefusedAndLeftAsItIs) {
  const fs::path d = demcp::test::scratch_dir("resume_mixed");
  const fs::path a = d / "a", b = d / "b";
  ASSERT_EQ(run_demcp("run" + small_run + " --max-steps 100 --out " + a.string()).code, 0);
  ASSERT_EQ(run_demcp("run" + small_run + " --seed 2 --max-steps 100 --out " + b.string()).code, 0);
  // b's config and checkpoints with a's CSV and frames.
  fs::copy_file(b / "config.yaml", a / "config.yaml", fs::copy_options::overwrite_existing);
  fs::remove_all(a / "checkpoint");
  fs::copy(b / "checkpoint", a / "checkpoint");
  const auto before = folder_bytes(a);
  const auto mixed = run_demcp("run --quiet --resume " + a.string() + " --max-steps 200");
  EXPECT_EQ(mixed.code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("stress_strain.csv does not belong to"), std::string::npos) << mixed.output;
  EXPECT_EQ(folder_bytes(a), before);

  // A CSV that lost a row before the checkpoint is no longer the run's either.
  const std::string csv = file_text(b / "stress_strain.csv");
  const std::size_t row3 = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1);
  std::ofstream(b / "stress_strain.csv", std::ios::binary) << csv.substr(0, row3) + csv.substr(csv.find('\n', row3 + 1));
  const auto gap = run_demcp("run --quiet --resume " + b.string() + " --max-steps 200");
  EXPECT_EQ(gap.code, 2) << gap.output;
  EXPECT_NE(gap.output.find("does not belong to"), std::string::npos) << gap.output;
}
