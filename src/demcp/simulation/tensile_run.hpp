// SPDX-License-Identifier: MIT
// `demcp run`: the tensile test protocol with its outputs (docs/outputs.md).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "demcp/config/config.hpp"
#include "demcp/model/system.hpp"
#include "demcp/io/checkpoint.hpp"

namespace demcp {

struct RunOptions {
  // Empty: the run writes no file and keeps its record in memory (the Python module without `out`);
  // it cannot be checkpointed then.
  std::filesystem::path out_dir;
  // out_dir is results/<name>: when another run holds it, the run goes to <out_dir>-2, -3, ...
  bool numbered_out_dir = false;
  bool quiet = false;
  std::int64_t max_steps = 0;  // from the command line; 0 = the config's loading.max_steps
  int threads = 0;             // 0 = by the problem size (backend/threads.hpp)
  std::string config_source;   // the config file, or "built-in default"
  bool resume = false;         // continue the run in out_dir from its latest checkpoint
  std::int64_t checkpoint_every = -1;  // from the command line; -1 = the config's checkpoint.every
  // Called with the step number at every progress point (output.progress_every), after that step's
  // outputs are written: lets a caller watch a run (the soak test samples memory here).
  std::function<void(std::uint64_t)> on_progress;

  bool writes_files() const { return !out_dir.empty(); }
};

struct RunOutcome {
  std::uint64_t steps = 0;
  double wall_s = 0;
  bool fractured = false;
  std::string stop_reason;  // summary.json's stop_reason
};

// Runs the test, writing config.yaml, stress_strain.csv, vtk/series.pvd, summary.json and
// stress_strain.png into out_dir, which it claims first (claim_output_folder: new or empty). NaN or
// blow-up throws NumericalError after the outputs already written are closed in a valid state.
RunOutcome run_tensile_test(const Config& config, const RunOptions& options);

// `demcp run --resume DIR`: continues the run in DIR from its latest checkpoint with the resolved
// config DIR/config.yaml, appending to its CSV and VTU series (rows and frames after the checkpoint,
// and the extra last row and frame of a stop off their schedules, are dropped first, so none is
// duplicated or missing). The result is bit-identical to a run that was never interrupted, whatever
// step it stopped at. Already at the step limit: prints that there is nothing to do and changes
// nothing. Throws InputError (exit 2) for a complete run (fractured, strain limit, budget), a folder
// whose stress_strain.csv does not belong to its checkpoint, or a run without a step limit.
RunOutcome resume_tensile_test(const std::filesystem::path& dir, const RunOptions& options);

// The System's elements, bonds, cell, clock and counters as checkpoint data: all of a checkpoint but
// the run's own state (grips, run checks) that run_tensile_test adds.
CheckpointData checkpoint_of(const System& s);

}  // namespace demcp
