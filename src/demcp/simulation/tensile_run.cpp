// SPDX-License-Identifier: MIT
#include "demcp/simulation/tensile_run.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <fmt/format.h>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/run_checks.hpp"
#include "demcp/simulation/run_limits.hpp"
#include "demcp/simulation/run_resume.hpp"
#include "demcp/simulation/run_state.hpp"
#include "demcp/simulation/tensile_simulation.hpp"
#include "demcp/simulation/slip_outputs.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/output_files.hpp"

namespace demcp {

namespace fs = std::filesystem;

namespace {

double grip_hold_length(const Config& c, const SpecimenGeometry& g, double r_max) {
  const double user = c.get_real("loading.grip_hold_length");
  if (user > 0) return user;
  return g.shape == SpecimenShape::dogbone ? 0.5 * g.grip_length : 2.5 * r_max;
}

RunChecks make_checks(const Config& c, const System& s, const RunState& st) {
  // The energy of a 10^-6 strain of the bond modulus over the elements' volume: below it a kinetic
  // energy is no sign of a blow-up (an unloaded specimen's round-off is far below).
  double volume = 0;
  for (double r : s.elements.radius) volume += 4.0 / 3.0 * M_PI * r * r * r;
  return RunChecks(s, {.quasi_static_limit = c.get_real("checks.quasi_static_limit"),
                       .escape_margin = c.get_real("checks.escape_margin"),
                       .quasi_static_from = st.rig.ramp_time,
                       .energy_floor = 0.5 * c.get_real("bonds.modulus") * 1e-12 * volume});
}

RunOutcome run_to_end(TensileSimulation& sim) {
  sim.driver().step(std::numeric_limits<std::uint64_t>::max());
  return sim.driver().finish();
}

// plasticity.reference_rate 0: γ̇₀ is the grips' nominal strain rate (docs/crystal_plasticity.md).
void set_reference_rate(System& s, const TensileRig& rig) {
  SlipLaw& law = s.model.plasticity.law;
  if (s.model.plasticity.enabled && law.reference_rate == 0) law.reference_rate = 2 * rig.velocity / rig.grip_gap0;
}

}  // namespace

CheckpointData checkpoint_of(const System& s) {
  CheckpointData d;
  static_cast<State&>(d) = s;
  return d;
}

RunOutcome run_tensile_test(const Config& config, const RunOptions& opt) {
  return run_to_end(*TensileSimulation::start(config, opt));
}

RunOutcome resume_tensile_test(const fs::path& dir, const RunOptions& opt) {
  const auto sim = TensileSimulation::resume(dir, opt);
  if (sim->at_step_limit()) return {sim->system().step, 0.0, false, stop_reason_name(StopReason::step_limit)};
  return run_to_end(*sim);
}

std::unique_ptr<TensileSimulation> TensileSimulation::start(const Config& config, const RunOptions& opt) {
  threads::configure_threads(opt.threads);
  // Before the assembly: a periodic cell is never a tensile specimen, whatever its size.
  config.require(config.get_string("specimen.shape") != "periodic", "specimen.shape",
                 "a tensile run needs an open specimen (dogbone, cylinder or box); periodic cells are for `demcp elastic`");
  UnloadSchedule unloading = unload_schedule(config);  // refused before the assembly's work
  Assembly a = build_assembly(config);
  std::unique_ptr<TensileSimulation> sim(new TensileSimulation(config));
  sim->s_ = std::move(a.system);
  System& s = sim->s_;
  threads::configure_threads(opt.threads, s.elements.size());
  double r_max = 0;
  for (double r : s.elements.radius) r_max = std::max(r_max, r);
  double ramp = config.get_real("loading.ramp_time");
  if (ramp <= 0) ramp = 3.0 * a.geometry.total_length() / std::sqrt(s.model.bond.modulus / s.model.density);
  RunState& st = sim->st_;
  st.unloading = std::move(unloading);
  st.rig = setup_tensile(s, a.geometry, config.get_real("loading.velocity"),
                         grip_hold_length(config, a.geometry, r_max), ramp);
  st.lateral = lateral_gauge(s, st.rig, a.geometry.shape != SpecimenShape::box);
  st.floaters_removed = a.floaters_removed;
  st.critical_dt = a.critical_dt;
  set_reference_rate(s, st.rig);
  evaluate_forces(s, true);
  // Viscous damping is integrated explicitly: the mid-step velocity is scaled by 1 - c dt per step,
  // which grows without bound from c dt = 2 on, whatever the bonds; below it their stiffness narrows
  // the stable range further (c dt < 2 - (omega dt)^2 / 2 for a linear mode), which the blow-up
  // bounds catch.
  const double viscous = config.get_real("dynamics.viscous_damping");
  config.require(viscous * s.dt < 2.0, "dynamics.viscous_damping",
                 fmt::format("{:g} 1/s times the time step {:g} s is {:g}: the explicit damping is stable only below 2",
                             viscous, s.dt, viscous * s.dt));
  st.max_steps = config.get_int("loading.max_steps");
  if (st.max_steps <= 0) {
    // Each unload-reload adds at most twice its strain to the grips' travel and two turns, each a
    // ramp's time that does not move the grips on.
    double unload_strain = 0;
    for (double u : config.get_real_list("loading.unload_at")) unload_strain += 2.0 * u;
    const double turns = 2.0 * static_cast<double>(config.get_real_list("loading.unload_at").size());
    const StepBudget budget = step_budget({.max_strain = config.get_real("loading.max_strain") + unload_strain,
                                           .grip_gap0 = st.rig.grip_gap0,
                                           .velocity = st.rig.velocity,
                                           .ramp_time = ramp + 2.0 * turns * ramp,
                                           .dt = s.dt});
    if (budget.steps == 0 && opt.max_steps <= 0) throw InputError(budget.problem);
    st.max_steps = budget.steps;
  }
  RunOptions o = opt;
  if (opt.writes_files()) {
    o.out_dir = claim_output_folder(opt.out_dir, "config.yaml", opt.numbered_out_dir);
    write_file_atomically(o.out_dir / "config.yaml", to_yaml(config));
  }
  if (a.timestep_above_critical)
    std::cerr << "demcp: warning: dynamics.timestep " << s.dt << " s is above the critical time step "
              << st.critical_dt << " s (allowed by dynamics.allow_unstable_timestep); expect a blow-up\n";
  sim->checks_.emplace(make_checks(config, s, st));
  sim->driver_.emplace(sim->config_, o, s, st, *sim->checks_, nullptr);
  return sim;
}

std::unique_ptr<TensileSimulation> TensileSimulation::resume(const fs::path& dir, const RunOptions& opt) {
  const fs::path config_path = dir / "config.yaml";
  if (!fs::exists(config_path)) throw InputError("--resume " + dir.string() + ": no config.yaml there; is it a demcp run folder?");
  remove_stale_temp_files(dir, true);  // left by a killed run
  std::unique_ptr<TensileSimulation> sim(new TensileSimulation(load_config(config_path.string(), {})));
  const Config& config = sim->config_;
  const int keep = static_cast<int>(config.get_int("checkpoint.keep"));
  CheckpointRotation rotation(dir / "checkpoint", static_cast<std::size_t>(keep));
  const auto latest = rotation.latest();
  if (!latest) throw InputError("--resume " + dir.string() + ": no checkpoint in " + (dir / "checkpoint").string());
  CheckpointData d = read_checkpoint(*latest);
  const std::string source = "checkpoint '" + latest->string() + "'";
  if (d.config_hash != config_hash(config))
    throw InputError(source + ": it was written with a different configuration than " + config_path.string() +
                     " (edited since?)");
  const ResumeMarks marks = resume_marks(d.run_state_json, source);
  if (!marks.finished.empty())
    throw InputError("--resume " + dir.string() + ": the run is complete (" + marks.finished + " at step " +
                     std::to_string(d.step) + "); there is nothing to continue. Start a new run to test further (e.g. "
                     "with a larger loading.max_strain or a lower loading.fracture_drop)");
  System& s = sim->s_;
  s.model = model_from_config(config);
  static_cast<State&>(s) = std::move(static_cast<State&>(d));
  threads::configure_threads(opt.threads, s.elements.size());
  RunState& st = sim->st_;
  st.unloading = unload_schedule(config);
  restore_run_state(d, latest->string(), st, s);
  st.lateral = lateral_gauge(s, st.rig, config.get_string("specimen.shape") != "box");
  set_reference_rate(s, st.rig);
  const std::int64_t max_steps = opt.max_steps > 0 ? opt.max_steps : st.max_steps;
  if (max_steps <= 0)
    throw InputError("--resume " + dir.string() + ": the run has no step limit of its own (" +
                     "loading.velocity is 0 or its budget could not be computed); give --max-steps");
  if (static_cast<std::int64_t>(s.step) >= max_steps) {
    // Idempotent: a second resume with the same limit finds the run where the first left it.
    std::cout << "demcp: nothing to do: the run in " << dir.string() << " is at step " << s.step
              << ", its step limit is " << max_steps << "; give a larger --max-steps to continue it\n";
    return sim;
  }
  // The rows the resume keeps must be those the checkpoint was written after: otherwise the CSV (or the
  // config and checkpoints) came from another run.
  const CurveSoFar curve =
      read_curve_so_far(dir / "stress_strain.csv", kept_output_step(s.step, config.get_int("output.record_every")));
  if (curve.digest.value() != marks.csv_digest)
    throw InputError("--resume " + dir.string() + ": " + (dir / "stress_strain.csv").string() +
                     " does not belong to " + latest->string() + " (its rows up to step " + std::to_string(s.step) +
                     " differ from those the run had written when it saved that checkpoint): the folder mixes "
                     "files of two runs");
  st.csv_digest = curve.digest;
  const double dt0 = initial_timestep(config, st.critical_dt);  // as build_assembly set it
  s.dt_fraction = dt0 > st.critical_dt ? 0.0 : dt0 / st.critical_dt;
  build_adjacency(s);
  if (s.model.plasticity.enabled && s.slip_state.size() != s.elements.size())
    throw InputError(source + ": it has no slip state for plasticity.model slip");
  backend::setup_slip(s);
  RunOptions o = opt;
  o.out_dir = dir;
  sim->checks_.emplace(make_checks(config, s, st));
  sim->checks_->restore(d.run_state_json, source);
  sim->driver_.emplace(config, o, s, st, *sim->checks_, &curve);
  return sim;
}

}  // namespace demcp
