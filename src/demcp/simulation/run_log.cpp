// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_log.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <fmt/format.h>

namespace demcp {

void log_run_start(std::ostream& log, const RunOptions& opt, const System& s, const RunState& st,
                   std::int64_t max_steps, int threads, bool resumed) {
  log << "demcp " << DEMCP_VERSION << ": tensile test, config " << opt.config_source
      << (resumed ? " (resumed at step " + std::to_string(s.step) + ")" : "") << "\n"
      << "  " << s.elements.size() << " elements, " << s.bonds.size() << " bonds, " << s.model.grain_g.size()
      << " grains, " << st.floaters_removed << " floaters removed\n"
      << "  dt " << s.dt << " s (critical " << st.critical_dt << " s), grip speed " << st.rig.velocity
      << " m/s, up to " << max_steps << " steps, " << threads << " threads\n"
      << "  output " << opt.out_dir.string() << "\n";
}

ProgressLine::Fields progress_fields(const TensileReading& last, const System& s) {
  char stress[64];
  std::snprintf(stress, sizeof stress, "%.2f MPa", last.stress / 1e6);
  char strain[32];
  std::snprintf(strain, sizeof strain, "%.4f", last.strain);
  return {{"strain", strain},
          {"stress", stress},
          {"broken", std::to_string(s.counters.broken_tension + s.counters.broken_shear)}};
}

void log_run_end(std::ostream& log, const System& s, double wall_s, double steps_per_s, bool fractured,
                 StopReason stop, std::int64_t max_steps, const CurveMetrics& m) {
  log << "  done: " << s.step << " steps in " << wall_s << " s, "
      << format_rate(steps_per_s * static_cast<double>(s.elements.size())) << " el-steps/s; "
      << (fractured                          ? std::string("fractured")
          : stop == StopReason::strain_limit ? std::string("reached the strain limit")
                                             : "stopped at the step limit (" + std::to_string(max_steps) + ")")
      << "\n"
      << "  E = " << (std::isnan(m.youngs_modulus) ? std::string("n/a (too few records after the start-up ramp)")
                                                    : fmt::format("{:g} GPa", m.youngs_modulus / 1e9))
      << ", ultimate " << m.ultimate_stress / 1e6 << " MPa at strain " << m.strain_at_ultimate << "\n";
}

}  // namespace demcp
