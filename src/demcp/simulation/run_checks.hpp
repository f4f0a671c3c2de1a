// SPDX-License-Identifier: MIT
// Checks that protect a tensile run's results, made at each record of stress_strain.csv (not every
// step): the quasi-static ratio (docs/model.md §6), elements leaving the domain, and the intact bond
// network falling into pieces. Each problem is reported once, as a warning line, and summarised in
// summary.json; the state travels in the checkpoint so a resumed run reports the same. A run that has
// blown up (blow_up below) stops with a NumericalError.
#pragma once
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "demcp/analysis/integrity.hpp"
#include "demcp/model/system.hpp"

namespace demcp {

struct RunCheckSettings {
  double quasi_static_limit = 0.05;  // checks.quasi_static_limit
  double escape_margin = 0.5;        // checks.escape_margin, a fraction of the largest initial extent
  double quasi_static_from = 0;      // the ratio is checked from this time on: the end of the ramp (s)
  double energy_floor = 0;           // J, the kinetic energy below which no blow-up is called (blow_up)
};

// What one record shows of a run's energy and lengths, for the blow-up bounds.
struct BlowUpInputs {
  std::size_t elements = 0;
  std::size_t escaped = 0;            // free elements out of the domain by the blow-up margin
  double kinetic_energy_free = 0;     // J, of the free elements
  double grip_work = 0;               // J, done by the grips on the specimen so far
  double energy_floor = 0;            // J
  double extensometer_elongation = 0; // m
  double grip_elongation = 0;         // m, of the grips' distance
  double grip_gap0 = 0;               // m, the grips' initial distance
};

// Bounds no physical state of a tensile test crosses (a run that crosses one has blown up: a time step
// above the stable one, an unstable model). Why the record crosses one, or empty:
// - more than blow_up_escaped_fraction of the elements out of the domain, farther than
//   blow_up_escape_margin of the specimen's largest extent (or checks.escape_margin, if larger: a
//   small warning margin must not make a fast run a blow-up) plus the grips' elongation from its
//   initial box;
// - the free elements' kinetic energy above blow_up_energy_factor times the grips' work plus the floor:
//   the grips are the only source of energy (bonds, contacts and the many-body term are conservative,
//   damping and bond failure only take energy away), so outside a blow-up it stays below the work;
// - the extensometer longer by more than the grips' elongation plus blow_up_length_slack of their gap
//   (the markers lie between the grips, and what is between them shortens elastically by far less),
//   or shorter than its initial length by that slack.
inline constexpr double blow_up_escaped_fraction = 0.01;
inline constexpr double blow_up_escape_margin = 0.5;
inline constexpr double blow_up_energy_factor = 10.0;
inline constexpr double blow_up_length_slack = 0.1;
std::string blow_up(const BlowUpInputs& in);

// The kinetic energy (translation and rotation) of the free elements, J.
double free_kinetic_energy(const System& s);

class RunChecks {
 public:
  // The initial bounding box is that of elements.x_ref; the buffers are sized here, once.
  RunChecks(const System& s, const RunCheckSettings& settings);

  // One record: `unbalanced_ratio` is the record's unbalanced-force ratio. A problem seen for the
  // first time prints one line "demcp: warning: ..." to `warn`.
  void at_record(const System& s, double unbalanced_ratio, std::ostream& warn);

  // The energy the grips put into the specimen over a step (J); kept for the energy bound.
  void add_grip_work(double joules) { grip_work_ += joules; }
  double grip_work() const { return grip_work_; }

  // After at_record: throws NumericalError "numerical failure at step N: <why>" when the record shows
  // the run blown up (blow_up). The lengths are the record's extensometer and grip elongations (m)
  // and the grips' initial distance.
  void check_bounds(const System& s, double extensometer_elongation, double grip_elongation, double grip_gap0) const;

  // The summary.json fields (quasi_static_*, elements_escaped*, pieces*, free_elements*, warnings).
  void add_to_summary(nlohmann::json& summary) const;

  // The state between records, as JSON text for the checkpoint, and back. restore throws
  // InputError naming `source` if the text is not what save wrote.
  std::string save() const;
  void restore(const std::string& text, const std::string& source);

 private:
  void warn_once(std::ostream& out, std::string message);

  RunCheckSettings settings_;
  Box box_;
  double margin_ = 0;          // m
  double blow_up_margin_ = 0;  // m
  PieceCounter pieces_;
  // What the records have shown so far.
  double grip_work_ = 0;  // J
  double ratio_max_ = 0;
  std::uint64_t ratio_exceeded_records_ = 0;
  std::optional<std::uint64_t> ratio_first_step_, escape_first_step_, separation_step_;
  std::size_t escaped_ = 0, escaped_max_ = 0;
  Pieces last_{};
  std::size_t pieces_max_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace demcp
