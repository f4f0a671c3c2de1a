// SPDX-License-Identifier: MIT
// What a tensile run tells its user on standard output: the opening lines, the progress line's
// fields and the closing lines (--quiet silences them all).
#pragma once
#include <cstdint>
#include <ostream>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/io/progress.hpp"
#include "demcp/simulation/run_limits.hpp"
#include "demcp/simulation/run_state.hpp"
#include "demcp/simulation/tensile_run.hpp"

namespace demcp {

void log_run_start(std::ostream& log, const RunOptions& opt, const System& s, const RunState& st,
                   std::int64_t max_steps, int threads, bool resumed);

// The progress line's strain, stress and broken-bond fields for the latest reading.
ProgressLine::Fields progress_fields(const TensileReading& last, const System& s);

void log_run_end(std::ostream& log, const System& s, double wall_s, double steps_per_s, bool fractured,
                 StopReason stop, std::int64_t max_steps, const CurveMetrics& m);

}  // namespace demcp
