// SPDX-License-Identifier: MIT
#include "demcp/simulation/tensile_driver.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/io/json_summary.hpp"
#include "demcp/simulation/fields.hpp"
#include "demcp/simulation/frames.hpp"
#include "demcp/simulation/run_log.hpp"
#include "demcp/simulation/run_plot.hpp"
#include "demcp/simulation/run_summary.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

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

// The energy the grips put into the specimen per second: minus the bond forces on the grip elements
// (the specimen's pull on them) dotted with their velocities.
double grip_power(const System& s, const TensileRig& rig) {
  double p = 0;
  for (const auto* grip : {&rig.grip_bottom, &rig.grip_top})
    for (std::uint32_t e : *grip) p -= s.elements.force[e].dot(s.elements.v[e]);
  return p;
}

// A resume keeps the rows and frames of the record and frame schedules up to the checkpoint: a stop
// off a schedule wrote one more at its last step, which the uninterrupted run does not have.
CsvWriter open_csv(const RunOptions& opt, const System& s, bool resumed, std::int64_t record_every) {
  const auto path = opt.out_dir / "stress_strain.csv";
  return resumed ? CsvWriter::reopen(path, stress_strain_header(),
                                     static_cast<std::int64_t>(kept_output_step(s.step, record_every)))
                 : CsvWriter(path, stress_strain_header());
}

std::optional<PvdSeries> open_series(const RunOptions& opt, const System& s, bool resumed, std::int64_t vtk_every) {
  std::optional<PvdSeries> series;
  if (resumed) {
    const std::uint64_t kept = kept_output_step(s.step, vtk_every);
    series.emplace(PvdSeries::reopen(opt.out_dir / "vtk" / "series.pvd", static_cast<std::int64_t>(kept)));
    remove_frames_after(series->frame_path(0).parent_path(), kept);
  } else {
    series.emplace(opt.out_dir / "vtk" / "series.pvd");
  }
  return series;
}

}  // namespace

TensileDriver::TensileDriver(const Config& config, const RunOptions& opt, System& s, RunState& st, RunChecks& checks,
                             const CurveSoFar* resumed)
    : config_(config),
      opt_(opt),
      s_(s),
      st_(st),
      checks_(checks),
      max_strain_(config.get_real("loading.max_strain")),
      drop_(config.get_real("loading.fracture_drop")),
      floor_(fracture_floor(config.get_real("bonds.modulus"))),
      max_steps_(opt.max_steps > 0 ? opt.max_steps : st.max_steps),
      record_every_(config.get_int("output.record_every")),
      vtk_every_(config.get_int("output.vtk_every")),
      progress_every_(config.get_int("output.progress_every")),
      checkpoint_every_(opt.checkpoint_every >= 0 ? opt.checkpoint_every : config.get_int("checkpoint.every")),
      limit_given_(opt.max_steps > 0 || config.get_int("loading.max_steps") > 0),
      hash_(config_hash(config)),
      threads_(threads::current_threads()),
      series_(opt.writes_files() && config.get_bool("output.vtk") ? open_series(opt, s, resumed != nullptr, vtk_every_)
                                                                  : std::nullopt),
      progress_(static_cast<double>(s.elements.size()), stdout_is_terminal(), opt.quiet, std::cout),
      t_start_(std::chrono::steady_clock::now()),
      step0_(s.step) {
  if (opt.writes_files()) {
    checkpoints_.emplace(opt.out_dir / "checkpoint", static_cast<std::size_t>(config.get_int("checkpoint.keep")));
    csv_.emplace(open_csv(opt, s, resumed != nullptr, record_every_));
  }
  if (resumed) {
    curve_ = resumed->rows;
    for (const StressStrainRow& r : curve_) {
      peak_ = std::max(peak_, r.stress_Pa);
      farthest_grip_strain_ = std::max(farthest_grip_strain_, r.grip_strain);
    }
  }
  if (!opt.quiet) log_run_start(std::cout, opt_, s_, st_, max_steps_, threads_, resumed != nullptr);
  if (!resumed) {
    write_record();
    write_vtk_frame();
  }
  t_loop_ = std::chrono::steady_clock::now();
}

TensileReading TensileDriver::write_record() {
  const System& s = s_;
  const TensileRig& rig = st_.rig;
  const TensileReading r = read_tensile(s, rig);
  const double ke = backend::kinetic_energy(s);
  if (!std::isfinite(r.stress) || !std::isfinite(ke)) check_finite(s);
  const double ratio = s.measures.unbalanced_ratio();
  const BondCounters& c = s.counters;
  const StressStrainRow row{.step = static_cast<double>(s.step),
                            .time_s = s.time,
                            .strain = r.strain,
                            .grip_strain = r.grip_strain,
                            .stress_Pa = r.stress,
                            .bonds_intact = static_cast<double>(intact_bonds(s)),
                            .bonds_broken_total = static_cast<double>(c.broken_tension + c.broken_shear),
                            .bonds_reformed_total = static_cast<double>(c.reformed),
                            .kinetic_energy_J = ke,
                            .unbalanced_force_ratio = ratio,
                            .bonds_broken_tension = static_cast<double>(c.broken_tension),
                            .bonds_broken_shear = static_cast<double>(c.broken_shear),
                            .bonds_failed_permanently = static_cast<double>(c.failed_permanently),
                            .bonds_created = static_cast<double>(c.created),
                            .kinetic_energy_free_J = backend::free_kinetic_energy(s),
                            .lateral_strain = lateral_strain(s, st_.lateral)};
  const StressStrainValues values = values_of(row);
  if (csv_) csv_->row(values.data());
  if (s.step % static_cast<std::uint64_t>(record_every_) == 0) st_.csv_digest.add(values);
  checks_.at_record(s, ratio, std::cerr);
  checks_.check_bounds(s, r.strain * rig.gauge0, r.grip_strain * rig.grip_gap0, rig.grip_gap0);
  curve_.push_back(row);
  peak_ = std::max(peak_, r.stress);
  return r;
}

void TensileDriver::write_vtk_frame() {
  if (!series_) return;
  const ElementFields f = compute_element_fields(s_, s_.elements.x_ref, s_.elements.x);
  demcp::write_frame(series_->frame_path(static_cast<std::int64_t>(s_.step)), s_, f);
  series_->append(static_cast<std::int64_t>(s_.step), s_.time);
}

std::filesystem::path TensileDriver::checkpoint() {
  if (!checkpoints_) throw InputError("checkpoint: the run has no output folder to write it to (give one: out=...)");
  const std::filesystem::path written = checkpoints_->write(s_.step, capture(s_, st_, checks_, hash_));
  checkpoint_step_ = s_.step;
  return written;
}

void TensileDriver::turn_grips(double direction) {
  if (!(direction >= -1 && direction <= 1))
    throw InputError(fmt::format("turn_grips: direction {:g}; allowed: -1 (push back) to 1 (pull)", direction));
  demcp::turn_grips(st_.rig, s_.time, direction);
}

void TensileDriver::limit_steps(std::int64_t max_steps) {
  max_steps_ = max_steps;
  limit_given_ = true;
}

bool TensileDriver::done() const { return stop_.has_value() || static_cast<std::int64_t>(s_.step) >= max_steps_; }

std::uint64_t TensileDriver::step(std::uint64_t n) {
  std::uint64_t taken = 0;
  while (taken < n && !done()) {
    ++taken;
    if (!advance()) break;
  }
  return taken;
}

bool TensileDriver::advance() {
  System& s = s_;
  const bool on_record = (s.step + 1) % static_cast<std::uint64_t>(record_every_) == 0;
  drive_grips(s, st_.rig);  // loading stage, then the time step (dynamics/step.cpp)
  demcp::step(s, on_record);
  checks_.add_grip_work(grip_power(s, st_.rig) * s.dt);
  if (on_record) {
    last_ = write_record();
    if (last_.strain >= max_strain_ || last_.grip_strain >= max_strain_) {
      stop_ = StopReason::strain_limit;
      return false;
    }
    // The stress is low by design between an unloading and the strain it left, and while the grips
    // are pushed back short of the farthest they have been (Simulation.turn_grips): no fracture there.
    const bool at_farthest = last_.grip_strain >= farthest_grip_strain_;
    farthest_grip_strain_ = std::max(farthest_grip_strain_, last_.grip_strain);
    if (!st_.unloading.in_excursion() && at_farthest &&
        fracture_seen(last_.stress, peak_, drop_, floor_, curve_.size())) {
      fractured_ = true;
      stop_ = StopReason::fractured;
      return false;
    }
    st_.unloading.at_record(last_, curve_.size() - 1, s.time, st_.rig);
  }
  if (vtk_every_ > 0 && s.step % static_cast<std::uint64_t>(vtk_every_) == 0) write_vtk_frame();
  if (checkpoints_ && checkpoint_every_ > 0 && s.step % static_cast<std::uint64_t>(checkpoint_every_) == 0)
    checkpoint();
  if (s.step % static_cast<std::uint64_t>(progress_every_) == 0) {
    if (!on_record) check_finite(s);
    const double fraction = std::max(std::max(last_.strain, last_.grip_strain) / max_strain_,
                                     static_cast<double>(s.step) / static_cast<double>(max_steps_));
    progress_.update(static_cast<std::int64_t>(s.step), std::min(1.0, fraction), progress_fields(last_, s));
    if (opt_.on_progress) opt_.on_progress(s.step);
  }
  return true;
}

CurveMetrics TensileDriver::metrics() const {
  // The envelope of the curve (no unload-reload excursion), and E from its records after the
  // start-up ramp only (curve_metrics.hpp).
  std::vector<double> times, strains, stresses;
  for (std::size_t k = 0; k < curve_.size(); ++k)
    if (st_.unloading.on_envelope(k)) {
      times.push_back(curve_[k].time_s);
      strains.push_back(curve_[k].strain);
      stresses.push_back(curve_[k].stress_Pa);
    }
  const auto after_ramp =
      static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), st_.rig.ramp_time) - times.begin());
  return compute_curve_metrics(strains, stresses, drop_, 0.3, 0.002, after_ramp);
}

double TensileDriver::loop_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop_).count();
}

nlohmann::json TensileDriver::summary() const {
  const double loop_s = loop_seconds();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  const double steps_per_s = loop_s > 0 ? static_cast<double>(s_.step - step0_) / loop_s : 0.0;
  const CurveMetrics m = metrics();
  return run_summary({.config = config_, .s = s_, .st = st_, .checks = checks_, .curve = curve_, .metrics = m,
                      .fractured = fractured_,
                      .stop = stop_.value_or(limit_given_ ? StopReason::step_limit : StopReason::step_budget),
                      .wall_s = wall, .loop_wall_s = loop_s, .steps_per_s = steps_per_s, .threads = threads_});
}

RunOutcome TensileDriver::finish() {
  progress_.finish();
  const double loop_s = loop_seconds();
  if (!stop_) stop_ = limit_given_ ? StopReason::step_limit : StopReason::step_budget;
  if (*stop_ != StopReason::step_limit) st_.finished = *stop_;
  // The checkpoint before the last record: a record off the schedule must not enter the state a
  // resume continues from (the uninterrupted run has no record there).
  if (checkpoints_ && (checkpoint_step_ != s_.step || st_.finished)) checkpoint();
  if (s_.step % static_cast<std::uint64_t>(record_every_) != 0) last_ = write_record();
  if (vtk_every_ == 0 || s_.step % static_cast<std::uint64_t>(vtk_every_) != 0) write_vtk_frame();
  if (*stop_ == StopReason::step_budget) {
    if (!(last_.strain >= max_strain_ || last_.grip_strain >= max_strain_))
      throw NumericalError("numerical failure at step " + std::to_string(s_.step) + ": the run's budget of " +
                           std::to_string(max_steps_) + " steps (three times what the grips need) ran out before " +
                           "loading.max_strain was reached (strain " + std::to_string(last_.strain) + ", grip strain " +
                           std::to_string(last_.grip_strain) + ")");
    stop_ = StopReason::strain_limit;
  }
  const CurveMetrics m = metrics();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start_).count();
  const double steps_per_s = loop_s > 0 ? static_cast<double>(s_.step - step0_) / loop_s : 0.0;
  const nlohmann::json j = run_summary({.config = config_, .s = s_, .st = st_, .checks = checks_, .curve = curve_,
                                        .metrics = m, .fractured = fractured_, .stop = *stop_, .wall_s = wall,
                                        .loop_wall_s = loop_s, .steps_per_s = steps_per_s, .threads = threads_});
  if (const auto note = timestep_lowered_note(config_, s_, st_); note && !opt_.quiet)
    std::cerr << "demcp: warning: " << *note << "\n";
  if (opt_.writes_files()) {
    write_json_atomically(opt_.out_dir / "summary.json", j);
    if (config_.get_bool("output.plot")) plot_stress_strain(config_, opt_.out_dir, opt_.quiet, std::cout);
  }
  if (!opt_.quiet) log_run_end(std::cout, s_, wall, steps_per_s, fractured_, *stop_, max_steps_, m);
  return {s_.step, wall, fractured_, stop_reason_name(*stop_)};
}

}  // namespace demcp
