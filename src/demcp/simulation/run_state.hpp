// SPDX-License-Identifier: MIT
// The state of a tensile run besides the System: the rig, the run's limits and records, the
// unload-reload schedule, and how it travels in a checkpoint (the loading arrays and the run-state
// JSON) so that a resumed run continues bit for bit.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "demcp/config/config.hpp"
#include "demcp/model/system.hpp"
#include "demcp/io/checkpoint.hpp"
#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/run_checks.hpp"
#include "demcp/simulation/run_limits.hpp"
#include "demcp/simulation/run_resume.hpp"
#include "demcp/simulation/unloading.hpp"

namespace demcp {

struct RunState {
  TensileRig rig;
  LateralGauge lateral;  // recomputed from x_ref on resume, not saved
  UnloadSchedule unloading{{}, 0.1};
  std::int64_t max_steps = 0;  // loading.max_steps, else the run's budget; 0: none (only --max-steps bounds it)
  int floaters_removed = 0;
  double critical_dt = 0;
  RowDigest csv_digest;                // of the CSV rows on the record schedule so far
  std::optional<StopReason> finished;  // the test is complete: fractured, strain limit or budget
};

// The checkpoint of the run: the System (checkpoint_of), the rig and run figures in the loading
// arrays, the run checks, CSV digest, grip turn and unload-reload branches in the run-state JSON.
CheckpointData capture(const System& s, const RunState& r, const RunChecks& checks, std::uint64_t config_hash);

// What a resume reads back before it rebuilds the run: the CSV digest the checkpoint was written
// after and whether the test is complete ("" when not).
struct ResumeMarks {
  std::uint64_t csv_digest = 0;
  std::string finished;
};
ResumeMarks resume_marks(const std::string& run_state, const std::string& source);

// The rig, run figures and grain matrices from the loading arrays, and the grip turn and unload-reload
// branches from the run-state JSON (a checkpoint without them: none). Throws InputError naming `path`
// when they are malformed.
void restore_run_state(const CheckpointData& d, const std::string& path, RunState& r, System& s);

}  // namespace demcp
