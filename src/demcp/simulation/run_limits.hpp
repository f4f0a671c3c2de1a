// SPDX-License-Identifier: MIT
// How long a tensile run may go and how it ends: the step budget when no step limit is given, the
// fracture test, and the reasons a run stops (summary.json `stop_reason`).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace demcp {

// The most steps a run may be given by its own budget: beyond this the configuration cannot be what
// was meant (10^10 steps of even 1 000 elements are 10^13 element-steps, weeks at 5 M per second).
inline constexpr double max_budget_steps = 1e10;

struct StepBudgetInputs {
  double max_strain;  // loading.max_strain
  double grip_gap0;   // m, initial distance of the grips
  double velocity;    // m/s, each grip's full speed (loading.velocity)
  double ramp_time;   // s, the start-up ramp in effect
  double dt;          // s, the time step
};

struct StepBudget {
  std::int64_t steps = 0;  // 0 when there is none
  std::string problem;     // why there is none, naming the keys; empty when there is one
};

// Without a step limit the run stops at three times the steps the grips need to reach max_strain:
// ceil(3 (max_strain gap0 / (2 v) + ramp/2) / dt), computed in double. There is none when that is not
// a finite number of 1 to max_budget_steps steps: a grip speed of 0 never strains the specimen; a tiny
// time step or a huge max_strain or ramp_time need too many steps.
StepBudget step_budget(const StepBudgetInputs& in);

// The least peak stress that is load and not round-off: 10^-6 of the bond modulus, the stress of a
// one-microstrain stretch (an unloaded specimen reads about 10^-18 of the modulus).
double fracture_floor(double bond_modulus);

// Fracture: after at least three records, the stress fell below `drop` times a peak that reached the
// floor.
bool fracture_seen(double stress, double peak, double drop, double floor, std::size_t records);

enum class StopReason {
  fractured,     // the stress fell below loading.fracture_drop of its peak
  strain_limit,  // loading.max_strain reached
  step_limit,    // --max-steps or loading.max_steps reached: the run can be resumed
  step_budget,   // the run's own budget (step_budget) ran out
};

// "fractured", "strain_limit", "step_limit", "step_budget".
std::string stop_reason_name(StopReason r);

}  // namespace demcp
