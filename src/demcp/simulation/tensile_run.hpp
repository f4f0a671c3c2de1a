// SPDX-License-Identifier: MIT
// `demcp run`: the tensile test protocol with its outputs (INTERFACE.md "Files a run writes").
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "demcp/config/config.hpp"
#include "demcp/dynamics/system.hpp"
#include "demcp/io/checkpoint.hpp"

namespace demcp {

struct RunOptions {
  std::filesystem::path out_dir;
  bool quiet = false;
  std::int64_t max_steps = 0;  // from the command line; 0 = the config's loading.max_steps
  int threads = 0;             // 0 = by the problem size (backend/threads.hpp)
  std::string config_source;   // the config file, or "built-in default"
  bool resume = false;         // continue the run in out_dir from its latest checkpoint
  std::int64_t checkpoint_every = -1;  // from the command line; -1 = the config's checkpoint.every
  // Called with the step number at every progress point (output.progress_every), after that step's
  // outputs are written: lets a caller watch a run (the soak test samples memory here).
  std::function<void(std::uint64_t)> on_progress;
};

struct RunOutcome {
  std::uint64_t steps = 0;
  double wall_s = 0;
  bool fractured = false;
};

// Runs the test, writing config.yaml, stress_strain.csv, vtk/series.pvd, summary.json and
// stress_strain.png into out_dir (which must exist and be empty). NaN or blow-up throws
// NumericalError after the outputs already written are closed in a valid state.
RunOutcome run_tensile_test(const Config& config, const RunOptions& options);

// `demcp run --resume DIR`: continues the run in DIR from its latest checkpoint with the resolved
// config DIR/config.yaml, appending to its CSV and VTU series (rows and frames after the checkpoint
// are dropped first, so none is duplicated or missing). The result is bit-identical to a run that
// was never interrupted.
RunOutcome resume_tensile_test(const std::filesystem::path& dir, const RunOptions& options);

// The System's elements, bonds, cell, clock and counters as checkpoint data: all of a checkpoint but
// the run's own state (grips, run checks) that run_tensile_test adds.
CheckpointData checkpoint_of(const System& s);

// Where a run goes when --out is not given: results/<name>/, or results/<name>-2/, -3/... when taken.
std::filesystem::path default_output_dir(const std::string& name);

}  // namespace demcp
