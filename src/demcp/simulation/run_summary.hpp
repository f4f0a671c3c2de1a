// SPDX-License-Identifier: MIT
// summary.json of a tensile run: one function, one line per key.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <nlohmann/json.hpp>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/config/config.hpp"
#include "demcp/simulation/run_state.hpp"
#include "demcp/simulation/stress_strain_record.hpp"

namespace demcp {

struct SummaryInputs {
  const Config& config;
  const System& s;
  const RunState& st;
  const RunChecks& checks;
  std::span<const StressStrainRow> curve;  // every record of the run, in order
  const CurveMetrics& metrics;             // of the curve's envelope (UnloadSchedule::on_envelope)
  bool fractured;
  StopReason stop;
  double wall_s, loop_wall_s, steps_per_s;
  int threads;
};

nlohmann::json run_summary(const SummaryInputs& in);

// The warning of a time step that rewiring lowered below the initial one (dynamics/step.hpp), or none.
std::optional<std::string> timestep_lowered_note(const Config& config, const System& s, const RunState& st);

}  // namespace demcp
