// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_limits.hpp"

#include <cmath>

#include <fmt/format.h>

namespace demcp {

StepBudget step_budget(const StepBudgetInputs& in) {
  const std::string bound =
      "; bound the run with loading.max_steps or --max-steps, or change these keys (the run's own budget is three "
      "times the steps the grips need to reach loading.max_strain)";
  if (!(in.velocity > 0))
    return {.problem = fmt::format("loading.velocity is {:g}: the grips never move, so loading.max_strain {:g} is "
                                 "never reached{}",
                                 in.velocity, in.max_strain, bound)};
  const double steps = std::ceil(3.0 * (in.max_strain * in.grip_gap0 / (2.0 * in.velocity) + 0.5 * in.ramp_time) / in.dt);
  if (!(steps >= 1 && steps <= max_budget_steps))
    return {.problem = fmt::format("the run would need {:.3g} steps, not 1 to {:.0e}: loading.max_strain {:g}, "
                                 "loading.velocity {:g} m/s, loading.ramp_time {:g} s (in effect) and the time step "
                                 "{:g} s (dynamics.timestep, dynamics.safety_factor){}",
                                 steps, max_budget_steps, in.max_strain, in.velocity, in.ramp_time, in.dt, bound)};
  return {.steps = static_cast<std::int64_t>(steps), .problem = {}};
}

double fracture_floor(double bond_modulus) { return 1e-6 * bond_modulus; }

bool fracture_seen(double stress, double peak, double drop, double floor, std::size_t records) {
  return records > 2 && peak >= floor && stress < drop * peak;
}

std::string stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::fractured: return "fractured";
    case StopReason::strain_limit: return "strain_limit";
    case StopReason::step_limit: return "step_limit";
    case StopReason::step_budget: return "step_budget";
  }
  return "unknown";
}

}  // namespace demcp
