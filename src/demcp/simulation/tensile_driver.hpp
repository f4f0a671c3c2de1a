// SPDX-License-Identifier: MIT
// A tensile run that can be stepped: the loop of `demcp run` with its outputs (stress_strain.csv,
// VTU frames, checkpoints, progress), taken a number of steps at a time, and its end (the last
// record and frame, summary.json, the plot). run_tensile_test and resume_tensile_test build one and
// run it to its end; a caller that watches or steers a run (a script, a notebook) can step it.
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>
#include <nlohmann/json.hpp>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/config/config.hpp"
#include "demcp/io/checkpoint.hpp"
#include "demcp/io/csv_writer.hpp"
#include "demcp/io/progress.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/simulation/run_state.hpp"
#include "demcp/simulation/stress_strain_record.hpp"
#include "demcp/simulation/tensile_run.hpp"

namespace demcp {

class TensileDriver {
 public:
  // Opens the outputs in opt.out_dir: new ones, or for a run `resumed` from a checkpoint the kept
  // rows and frames (run_resume.hpp), and prints the opening lines. A new run writes its first record
  // and frame here.
  TensileDriver(const Config& config, const RunOptions& opt, System& s, RunState& st, RunChecks& checks,
                const CurveSoFar* resumed);

  // Up to n time steps with their records, frames, checkpoints and progress; fewer when the test
  // ends first (fracture, strain limit, step limit). Returns the steps taken.
  std::uint64_t step(std::uint64_t n);
  bool done() const;

  // The latest row of stress_strain.csv.
  const StressStrainRow& record() const { return curve_.back(); }
  // Writes a checkpoint of the current step into the rotation and returns its path; throws
  // InputError for a run without an output folder.
  std::filesystem::path checkpoint();
  // The run's step limit from now on: the step number it stops at, as --max-steps sets it.
  void limit_steps(std::int64_t max_steps);
  // Turns the grips from now on to `direction` times their speed (1 pulls, 0 holds, -1 pushes back),
  // blended by a half cosine over the start-up ramp's time as unload-reload turns them.
  void turn_grips(double direction);
  // Every row of stress_strain.csv so far.
  const std::vector<StressStrainRow>& curve() const { return curve_; }
  // summary.json's figures as they stand now.
  nlohmann::json summary() const;

  // Ends the run: the closing checkpoint, the last record and frame when the stop was off their
  // schedules, summary.json, the plot and the closing lines.
  RunOutcome finish();

 private:
  bool advance();  // one step; false when the test has ended
  TensileReading write_record();
  void write_vtk_frame();
  CurveMetrics metrics() const;
  double loop_seconds() const;

  const Config& config_;
  RunOptions opt_;
  System& s_;
  RunState& st_;
  RunChecks& checks_;
  // The config's figures the loop reads, once.
  double max_strain_, drop_, floor_;
  std::int64_t max_steps_, record_every_, vtk_every_, progress_every_, checkpoint_every_;
  bool limit_given_;  // a limit the user gave ends the run as asked; the run's own budget running out does not
  std::uint64_t hash_;
  int threads_;
  std::optional<CheckpointRotation> checkpoints_;  // these two: none without an output folder
  std::optional<CsvWriter> csv_;
  std::optional<PvdSeries> series_;
  std::vector<StressStrainRow> curve_;
  double peak_ = 0;
  double farthest_grip_strain_ = 0;  // the largest grip strain recorded: fracture is looked for there only
  TensileReading last_{};  // of the latest record in the loop
  std::optional<std::uint64_t> checkpoint_step_;
  std::optional<StopReason> stop_;
  bool fractured_ = false;
  ProgressLine progress_;
  std::chrono::steady_clock::time_point t_start_, t_loop_;
  std::uint64_t step0_;
};

}  // namespace demcp
