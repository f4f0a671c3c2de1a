// SPDX-License-Identifier: MIT
#include "demcp/simulation/tensile_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcp/analysis/curve_metrics.hpp"
#include "demcp/backend/cpu.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/io/checkpoint.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/io/csv_writer.hpp"
#include "demcp/io/json_summary.hpp"
#include "demcp/io/progress.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/fields.hpp"
#include "demcp/simulation/frames.hpp"
#include "demcp/simulation/run_checks.hpp"
#include "demcp/simulation/run_limits.hpp"
#include "demcp/simulation/run_resume.hpp"
#include "demcp/simulation/slip_outputs.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/output_files.hpp"
#include "demcp/util/process.hpp"

namespace demcp {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> csv_columns = {
    "step", "time_s", "strain", "grip_strain", "stress_Pa", "bonds_intact", "bonds_broken_total",
    "bonds_reformed_total", "kinetic_energy_J", "unbalanced_force_ratio", "bonds_broken_tension",
    "bonds_broken_shear", "bonds_failed_permanently", "bonds_created", "kinetic_energy_free_J"};

std::size_t intact_bonds(const System& s) {
  std::size_t n = 0;
  for (BondState st : s.bonds.state) n += st == BondState::intact;
  return n;
}

// Names the first element whose state is not finite, for the exit-3 message.
void check_finite(const System& s) {
  const Elements& e = s.elements;
  for (std::size_t k = 0; k < e.size(); ++k)
    if (!e.x[k].allFinite() || !e.v[k].allFinite() || !e.omega[k].allFinite())
      throw NumericalError("numerical failure at step " + std::to_string(s.step) + ": element " +
                           std::to_string(k) + " has a non-finite position or velocity (time step too large? "
                           "see dynamics.safety_factor)");
}

fs::path scripts_dir() {
  if (const char* env = std::getenv("DEMCP_SCRIPTS_DIR")) return env;
  return fs::path(DEMCP_SCRIPTS_DIR);
}

double grip_hold_length(const Config& c, const SpecimenGeometry& g, double r_max) {
  const double user = c.get_real("loading.grip_hold_length");
  if (user > 0) return user;
  return g.shape == SpecimenShape::dogbone ? 0.5 * g.grip_length : 2.5 * r_max;
}

}  // namespace

namespace {

// Everything a run needs besides the System, so a checkpoint can restore it.
struct RunState {
  TensileRig rig;
  std::int64_t max_steps = 0;  // loading.max_steps, else the run's budget; 0: none (only --max-steps bounds it)
  int floaters_removed = 0;
  double critical_dt = 0;
  RowDigest csv_digest;                 // of the CSV rows on the record schedule so far
  std::optional<StopReason> finished;   // the test is complete: fractured, strain limit or budget
};

// The energy the grips put into the specimen per second: minus the bond forces on the grip elements
// (the specimen's pull on them) dotted with their velocities.
double grip_power(const System& s, const TensileRig& rig) {
  double p = 0;
  for (const auto* grip : {&rig.grip_bottom, &rig.grip_top})
    for (std::uint32_t e : *grip) p -= s.elements.force[e].dot(s.elements.v[e]);
  return p;
}

// The checkpoint's run state: the run checks' JSON with the CSV digest and whether the test is complete.
std::string run_state_json(const RunChecks& checks, const RunState& st) {
  nlohmann::json j = nlohmann::json::parse(checks.save());
  j["csv_digest"] = st.csv_digest.value();
  j["finished"] = st.finished ? nlohmann::json(stop_reason_name(*st.finished)) : nlohmann::json(nullptr);
  return j.dump();
}

struct ResumeMarks {
  std::uint64_t csv_digest = 0;
  std::string finished;  // empty: not finished
};

ResumeMarks resume_marks(const std::string& run_state, const std::string& source) {
  try {
    const nlohmann::json j = nlohmann::json::parse(run_state);
    if (!j.contains("csv_digest") || !j.contains("finished"))
      throw InputError(source + ": written by an earlier demcp, without the CSV digest that ties the folder's files "
                                "together; finish that run with the version that started it");
    return {j.at("csv_digest").get<std::uint64_t>(),
            j.at("finished").is_null() ? std::string() : j.at("finished").get<std::string>()};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": the run state is malformed (" + e.what() + ")");
  }
}

// The rig and run figures travel in the checkpoint's loading arrays, in this fixed order.
void pack_run_state(const RunState& r, const System& s, CheckpointData& d) {
  d.loading_state = {r.rig.velocity, r.rig.ramp_time, r.rig.area, r.rig.grip_gap0, r.rig.gauge0,
                     static_cast<double>(r.max_steps), static_cast<double>(r.floaters_removed), r.critical_dt};
  for (const Mat3& g : s.model.grain_g)
    for (int k = 0; k < 9; ++k) d.loading_state.push_back(g(k / 3, k % 3));
  d.loading_ids.clear();
  for (const auto* list : {&r.rig.grip_bottom, &r.rig.grip_top, &r.rig.marker_low, &r.rig.marker_high}) {
    d.loading_ids.push_back(static_cast<std::uint32_t>(list->size()));
    d.loading_ids.insert(d.loading_ids.end(), list->begin(), list->end());
  }
}

void unpack_run_state(const CheckpointData& d, const std::string& path, RunState& r, System& s) {
  const auto& v = d.loading_state;
  if (v.size() < 8 || (v.size() - 8) % 9 != 0) throw InputError("checkpoint '" + path + "': loading state is malformed");
  r.rig.velocity = v[0];
  r.rig.ramp_time = v[1];
  r.rig.area = v[2];
  r.rig.grip_gap0 = v[3];
  r.rig.gauge0 = v[4];
  r.max_steps = static_cast<std::int64_t>(v[5]);
  r.floaters_removed = static_cast<int>(v[6]);
  r.critical_dt = v[7];
  s.model.grain_g.clear();
  for (std::size_t g = 8; g < v.size(); g += 9) {
    Mat3 m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = v[g + static_cast<std::size_t>(k)];
    s.model.grain_g.push_back(m);
  }
  std::size_t at = 0;
  for (auto* list : {&r.rig.grip_bottom, &r.rig.grip_top, &r.rig.marker_low, &r.rig.marker_high}) {
    if (at >= d.loading_ids.size()) throw InputError("checkpoint '" + path + "': loading ids are malformed");
    const std::size_t n = d.loading_ids[at++];
    if (at + n > d.loading_ids.size()) throw InputError("checkpoint '" + path + "': loading ids are malformed");
    list->assign(d.loading_ids.begin() + static_cast<std::ptrdiff_t>(at),
                 d.loading_ids.begin() + static_cast<std::ptrdiff_t>(at + n));
    for (std::uint32_t e : *list)
      if (e >= s.elements.size()) throw InputError("checkpoint '" + path + "': loading ids are out of range");
    at += n;
  }
}

CheckpointData capture(const System& s, const RunState& r, const RunChecks& checks, std::uint64_t config_hash) {
  CheckpointData d = checkpoint_of(s);
  d.config_hash = config_hash;
  pack_run_state(r, s, d);
  d.run_state_json = run_state_json(checks, r);
  return d;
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

RunOutcome run_loop(const Config& config, const RunOptions& opt, System& s, RunState& st, RunChecks& checks,
                    const CurveSoFar* resumed);

// plasticity.reference_rate 0: γ̇₀ is the grips' nominal strain rate (docs/crystal_plasticity.md).
void set_reference_rate(System& s, const TensileRig& rig) {
  SlipLaw& law = s.model.plasticity.law;
  if (s.model.plasticity.enabled && law.reference_rate == 0) law.reference_rate = 2 * rig.velocity / rig.grip_gap0;
}

}  // namespace

CheckpointData checkpoint_of(const System& s) {
  CheckpointData d;
  d.elements = s.elements;
  d.bonds = s.bonds;
  d.cell = s.cell;
  d.dt = s.dt;
  d.time = s.time;
  d.step = s.step;
  d.counters = s.counters;
  d.slip = s.slip_state;
  return d;
}

RunOutcome run_tensile_test(const Config& config, const RunOptions& opt) {
  threads::configure_threads(opt.threads);
  // Before the assembly: a periodic cell is never a tensile specimen, whatever its size.
  config.require(config.get_string("specimen.shape") != "periodic", "specimen.shape",
                 "a tensile run needs an open specimen (dogbone, cylinder or box); periodic cells are for `demcp elastic`");
  Assembly a = build_assembly(config);
  System& s = a.system;
  threads::configure_threads(opt.threads, s.elements.size());
  double r_max = 0;
  for (double r : s.elements.radius) r_max = std::max(r_max, r);
  double ramp = config.get_real("loading.ramp_time");
  if (ramp <= 0) ramp = 3.0 * a.geometry.total_length() / std::sqrt(s.model.bond.modulus / s.model.density);
  RunState st;
  st.rig = setup_tensile(s, a.geometry, config.get_real("loading.velocity"),
                         grip_hold_length(config, a.geometry, r_max), ramp);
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
    const StepBudget budget = step_budget({.max_strain = config.get_real("loading.max_strain"),
                                           .grip_gap0 = st.rig.grip_gap0,
                                           .velocity = st.rig.velocity,
                                           .ramp_time = ramp,
                                           .dt = s.dt});
    if (budget.steps == 0 && opt.max_steps <= 0) throw InputError(budget.problem);
    st.max_steps = budget.steps;
  }
  RunOptions o = opt;
  o.out_dir = claim_output_folder(opt.out_dir, "config.yaml", opt.numbered_out_dir);
  write_file_atomically(o.out_dir / "config.yaml", to_yaml(config));
  if (a.timestep_above_critical)
    std::cerr << "demcp: warning: dynamics.timestep " << s.dt << " s is above the critical time step "
              << st.critical_dt << " s (allowed by dynamics.allow_unstable_timestep); expect a blow-up\n";
  RunChecks checks = make_checks(config, s, st);
  return run_loop(config, o, s, st, checks, nullptr);
}

RunOutcome resume_tensile_test(const fs::path& dir, const RunOptions& opt) {
  const fs::path config_path = dir / "config.yaml";
  if (!fs::exists(config_path)) throw InputError("--resume " + dir.string() + ": no config.yaml there; is it a demcp run folder?");
  remove_stale_temp_files(dir, true);  // left by a killed run
  const Config config = load_config(config_path.string(), {});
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
  System s;
  s.model = model_from_config(config);
  s.elements = std::move(d.elements);
  s.bonds = std::move(d.bonds);
  s.cell = d.cell;
  s.dt = d.dt;
  s.time = d.time;
  s.step = d.step;
  s.counters = d.counters;
  s.slip_state = std::move(d.slip);
  threads::configure_threads(opt.threads, s.elements.size());
  RunState st;
  unpack_run_state(d, latest->string(), st, s);
  set_reference_rate(s, st.rig);
  const std::int64_t max_steps = opt.max_steps > 0 ? opt.max_steps : st.max_steps;
  if (max_steps <= 0)
    throw InputError("--resume " + dir.string() + ": the run has no step limit of its own (" +
                     "loading.velocity is 0 or its budget could not be computed); give --max-steps");
  if (static_cast<std::int64_t>(s.step) >= max_steps) {
    // Idempotent: a second resume with the same limit finds the run where the first left it.
    std::cout << "demcp: nothing to do: the run in " << dir.string() << " is at step " << s.step
              << ", its step limit is " << max_steps << "; give a larger --max-steps to continue it\n";
    return {s.step, 0.0, false, stop_reason_name(StopReason::step_limit)};
  }
  // The rows the resume keeps must be those the checkpoint was written after: otherwise the CSV (or the
  // config and checkpoints) came from another run.
  const CurveSoFar curve = read_curve_so_far(dir / "stress_strain.csv", csv_columns.size(),
                                             kept_output_step(s.step, config.get_int("output.record_every")));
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
  cpu::setup_slip(s);
  RunOptions o = opt;
  o.out_dir = dir;
  RunChecks checks = make_checks(config, s, st);
  checks.restore(d.run_state_json, source);
  return run_loop(config, o, s, st, checks, &curve);
}

namespace {

RunOutcome run_loop(const Config& config, const RunOptions& opt, System& s, RunState& st, RunChecks& checks,
                    const CurveSoFar* resumed) {
  const auto t_start = std::chrono::steady_clock::now();
  std::ostream& log = std::cout;
  const TensileRig& rig = st.rig;
  const double max_strain = config.get_real("loading.max_strain");
  const double drop = config.get_real("loading.fracture_drop");
  const std::int64_t max_steps = opt.max_steps > 0 ? opt.max_steps : st.max_steps;
  // A limit the user gave ends the run as asked; the run's own budget running out does not.
  const bool limit_given = opt.max_steps > 0 || config.get_int("loading.max_steps") > 0;
  const double floor = fracture_floor(config.get_real("bonds.modulus"));
  const auto record_every = config.get_int("output.record_every");
  const auto vtk_every = config.get_int("output.vtk_every");
  const auto progress_every = config.get_int("output.progress_every");
  const std::int64_t checkpoint_every = opt.checkpoint_every >= 0 ? opt.checkpoint_every : config.get_int("checkpoint.every");
  const bool vtk = config.get_bool("output.vtk");
  const std::uint64_t hash = config_hash(config);
  CheckpointRotation checkpoints(opt.out_dir / "checkpoint", static_cast<std::size_t>(config.get_int("checkpoint.keep")));

  const auto step0 = static_cast<std::int64_t>(s.step);
  // A resume keeps the rows and frames of the record and frame schedules up to the checkpoint: a stop
  // off a schedule wrote one more at its last step, which the uninterrupted run does not have.
  CsvWriter csv = resumed ? CsvWriter::reopen(opt.out_dir / "stress_strain.csv", csv_columns,
                                              static_cast<std::int64_t>(kept_output_step(s.step, record_every)))
                          : CsvWriter(opt.out_dir / "stress_strain.csv", csv_columns);
  std::optional<PvdSeries> series;
  if (vtk) {
    if (resumed) {
      const std::uint64_t kept = kept_output_step(s.step, vtk_every);
      series.emplace(PvdSeries::reopen(opt.out_dir / "vtk" / "series.pvd", static_cast<std::int64_t>(kept)));
      remove_frames_after(series->frame_path(0).parent_path(), kept);
    } else {
      series.emplace(opt.out_dir / "vtk" / "series.pvd");
    }
  }

  std::vector<double> times, strains, stresses;
  double peak = 0;
  if (resumed) {
    times = resumed->time;
    strains = resumed->strain;
    stresses = resumed->stress;
    for (double v : stresses) peak = std::max(peak, v);
  }

  const int threads = demcp::threads::current_threads();
  if (!opt.quiet) {
    log << "demcp " << DEMCP_VERSION << ": tensile test, config " << opt.config_source
        << (resumed ? " (resumed at step " + std::to_string(s.step) + ")" : "") << "\n"
        << "  " << s.elements.size() << " elements, " << s.bonds.size() << " bonds, " << s.model.grain_g.size()
        << " grains, " << st.floaters_removed << " floaters removed\n"
        << "  dt " << s.dt << " s (critical " << st.critical_dt << " s), grip speed " << rig.velocity
        << " m/s, up to " << max_steps << " steps, " << threads << " threads\n"
        << "  output " << opt.out_dir.string() << "\n";
  }

  bool fractured = false;
  auto write_vtk_frame = [&]() {
    if (!series) return;
    const ElementFields f = compute_element_fields(s, s.elements.x_ref, s.elements.x);
    write_frame(series->frame_path(static_cast<std::int64_t>(s.step)), s, f);
    series->append(static_cast<std::int64_t>(s.step), s.time);
  };
  auto record = [&]() {
    const TensileReading r = read_tensile(s, rig);
    const double ke = cpu::kinetic_energy(s);
    if (!std::isfinite(r.stress) || !std::isfinite(ke)) check_finite(s);
    const double ratio = s.measures.unbalanced_ratio();
    const BondCounters& c = s.counters;
    const double row[] = {static_cast<double>(s.step), s.time, r.strain, r.grip_strain, r.stress,
                          static_cast<double>(intact_bonds(s)),
                          static_cast<double>(c.broken_tension + c.broken_shear), static_cast<double>(c.reformed),
                          ke, ratio, static_cast<double>(c.broken_tension), static_cast<double>(c.broken_shear),
                          static_cast<double>(c.failed_permanently), static_cast<double>(c.created),
                          cpu::free_kinetic_energy(s)};
    csv.row(row);
    if (s.step % static_cast<std::uint64_t>(record_every) == 0) st.csv_digest.add(row);
    checks.at_record(s, ratio, std::cerr);
    checks.check_bounds(s, r.strain * rig.gauge0, r.grip_strain * rig.grip_gap0, rig.grip_gap0);
    times.push_back(s.time);
    strains.push_back(r.strain);
    stresses.push_back(r.stress);
    peak = std::max(peak, r.stress);
    return r;
  };
  std::optional<std::uint64_t> checkpoint_step;
  auto checkpoint = [&]() {
    checkpoints.write(s.step, capture(s, st, checks, hash));
    checkpoint_step = s.step;
  };

  ProgressLine progress(static_cast<double>(s.elements.size()), stdout_is_terminal(), opt.quiet, log);
  if (!resumed) {
    record();
    write_vtk_frame();
  }
  TensileReading last{};
  std::optional<StopReason> stop;
  const auto t_loop = std::chrono::steady_clock::now();
  while (static_cast<std::int64_t>(s.step) < max_steps) {
    const bool on_record = (s.step + 1) % static_cast<std::uint64_t>(record_every) == 0;
    drive_grips(s, rig);  // loading stage, then the time step (dynamics/step.cpp)
    step(s, on_record);
    checks.add_grip_work(grip_power(s, rig) * s.dt);
    if (on_record) {
      last = record();
      if (last.strain >= max_strain || last.grip_strain >= max_strain) {
        stop = StopReason::strain_limit;
        break;
      }
      if (fracture_seen(last.stress, peak, drop, floor, strains.size())) {
        fractured = true;
        stop = StopReason::fractured;
        break;
      }
    }
    if (vtk_every > 0 && s.step % static_cast<std::uint64_t>(vtk_every) == 0) write_vtk_frame();
    if (checkpoint_every > 0 && s.step % static_cast<std::uint64_t>(checkpoint_every) == 0) checkpoint();
    if (s.step % static_cast<std::uint64_t>(progress_every) == 0) {
      if (!on_record) check_finite(s);
      const double fraction = std::max(std::max(last.strain, last.grip_strain) / max_strain,
                                       static_cast<double>(s.step) / static_cast<double>(max_steps));
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.2f MPa", last.stress / 1e6);
      char strain_buf[32];
      std::snprintf(strain_buf, sizeof strain_buf, "%.4f", last.strain);
      progress.update(static_cast<std::int64_t>(s.step), std::min(1.0, fraction),
                      {{"strain", strain_buf},
                       {"stress", buf},
                       {"broken", std::to_string(s.counters.broken_tension + s.counters.broken_shear)}});
      if (opt.on_progress) opt.on_progress(s.step);
    }
  }
  progress.finish();
  const double loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop).count();
  if (!stop) stop = limit_given ? StopReason::step_limit : StopReason::step_budget;
  if (*stop != StopReason::step_limit) st.finished = *stop;
  // The checkpoint before the last record: a record off the schedule must not enter the state a
  // resume continues from (the uninterrupted run has no record there).
  if (checkpoint_step != s.step || st.finished) checkpoint();
  if (s.step % static_cast<std::uint64_t>(record_every) != 0) last = record();
  if (vtk_every == 0 || s.step % static_cast<std::uint64_t>(vtk_every) != 0) write_vtk_frame();
  if (*stop == StopReason::step_budget) {
    if (!(last.strain >= max_strain || last.grip_strain >= max_strain))
      throw NumericalError("numerical failure at step " + std::to_string(s.step) + ": the run's budget of " +
                           std::to_string(max_steps) + " steps (three times what the grips need) ran out before " +
                           "loading.max_strain was reached (strain " + std::to_string(last.strain) + ", grip strain " +
                           std::to_string(last.grip_strain) + ")");
    stop = StopReason::strain_limit;
  }
  // E from the records after the start-up ramp only (curve_metrics.hpp).
  const auto after_ramp =
      static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), rig.ramp_time) - times.begin());
  const CurveMetrics m = compute_curve_metrics(strains, stresses, drop, 0.3, 0.002, after_ramp);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const double steps_per_s = loop_s > 0 ? static_cast<double>(s.step - static_cast<std::uint64_t>(step0)) / loop_s : 0.0;
  nlohmann::json j;
  j["n_elements"] = s.elements.size();
  j["n_bonds"] = s.bonds.size();
  j["n_grains"] = s.model.grain_g.size();
  j["steps"] = s.step;
  j["dt_s"] = s.dt;
  j["wall_s"] = wall;
  j["loop_wall_s"] = loop_s;
  j["threads"] = threads;
  j["particle_steps_per_s"] = steps_per_s * static_cast<double>(s.elements.size());
  j["youngs_modulus_Pa"] = json_number_or_null(m.youngs_modulus);
  j["yield_stress_0p2_Pa"] = m.yield_stress ? nlohmann::json(*m.yield_stress) : nlohmann::json(nullptr);
  j["ultimate_stress_Pa"] = json_number_or_null(m.ultimate_stress);
  j["strain_at_ultimate"] = json_number_or_null(m.strain_at_ultimate);
  // A drop the run did not stop at (below the floor, or in a last record off the schedule) is no fracture.
  j["strain_at_fracture"] =
      fractured && m.strain_at_fracture ? nlohmann::json(*m.strain_at_fracture) : nlohmann::json(nullptr);
  j["fractured"] = fractured;
  j["stop_reason"] = stop_reason_name(*stop);
  j["final_strain"] = strains.back();
  add_slip_summary(j, s, rig);
  j["bonds_broken_tension"] = s.counters.broken_tension;
  j["bonds_broken_shear"] = s.counters.broken_shear;
  j["bonds_reformed"] = s.counters.reformed;
  j["bonds_failed_permanently"] = s.counters.failed_permanently;
  j["bonds_created"] = s.counters.created;
  j["gauge_area_m2"] = rig.area;
  j["floaters_removed"] = st.floaters_removed;
  j["critical_dt_s"] = st.critical_dt;
  j["timestep_above_critical"] = s.dt > st.critical_dt;
  const double dt0 = initial_timestep(config, st.critical_dt);
  j["dt_initial_s"] = dt0;
  checks.add_to_summary(j);
  if (s.dt < dt0) {
    // Rewiring stiffened elements past the initial step's margin (dynamics/step.hpp): said once, here.
    const std::string note = fmt::format("the time step was lowered from {:g} s to {:g} s: bonds created by rewiring "
                                         "stiffened elements beyond the initial critical step",
                                         dt0, s.dt);
    j["warnings"].push_back(note);
    if (!opt.quiet) std::cerr << "demcp: warning: " << note << "\n";
  }
  write_json_atomically(opt.out_dir / "summary.json", j);

  if (config.get_bool("output.plot")) {
    // Absolute paths, so that no argument is taken for an option of the script.
    const fs::path dir = fs::absolute(opt.out_dir);
    std::vector<std::string> argv = {"/usr/bin/python3",
                                     fs::absolute(scripts_dir() / "plot_stress_strain.py").string(), dir.string(),
                                     "-o", (dir / "stress_strain.png").string()};
    const std::string ref = resolve_path(config, "output.reference_curve");
    if (!ref.empty()) argv.insert(argv.end(), {"--reference", fs::absolute(ref).string()});
    if (run_program(argv, true) != 0 && !opt.quiet)
      log << "  note: stress_strain.png not written (needs /usr/bin/python3 with matplotlib)\n";
  }
  if (!opt.quiet) {
    log << "  done: " << s.step << " steps in " << wall << " s, "
        << format_rate(steps_per_s * static_cast<double>(s.elements.size())) << " el-steps/s; "
        << (fractured                               ? std::string("fractured")
            : *stop == StopReason::strain_limit ? std::string("reached the strain limit")
                                                : "stopped at the step limit (" + std::to_string(max_steps) + ")")
        << "\n"
        << "  E = " << (std::isnan(m.youngs_modulus) ? std::string("n/a (too few records after the start-up ramp)")
                                                      : fmt::format("{:g} GPa", m.youngs_modulus / 1e9))
        << ", ultimate " << m.ultimate_stress / 1e6 << " MPa at strain "
        << m.strain_at_ultimate << "\n";
  }
  return {s.step, wall, fractured, stop_reason_name(*stop)};
}

}  // namespace

}  // namespace demcp
