// SPDX-License-Identifier: MIT
// Checks that protect a tensile run's results, made at each record of stress_strain.csv (not every
// step): the quasi-static ratio (MODEL.md §6), elements leaving the domain, and the intact bond
// network falling into pieces. Each problem is reported once, as a warning line, and summarised in
// summary.json; the state travels in the checkpoint so a resumed run reports the same.
#pragma once
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "demcp/analysis/integrity.hpp"
#include "demcp/dynamics/system.hpp"

namespace demcp {

struct RunCheckSettings {
  double quasi_static_limit = 0.05;  // checks.quasi_static_limit
  double escape_margin = 0.5;        // checks.escape_margin, a fraction of the largest initial extent
  double quasi_static_from = 0;      // the ratio is checked from this time on: the end of the ramp (s)
};

class RunChecks {
 public:
  // The initial bounding box is that of elements.x_ref; the buffers are sized here, once.
  RunChecks(const System& s, const RunCheckSettings& settings);

  // One record: `unbalanced_ratio` is the record's unbalanced-force ratio. A problem seen for the
  // first time prints one line "demcp: warning: ..." to `warn`.
  void at_record(const System& s, double unbalanced_ratio, std::ostream& warn);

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
  double margin_ = 0;  // m
  PieceCounter pieces_;
  // What the records have shown so far.
  double ratio_max_ = 0;
  std::uint64_t ratio_exceeded_records_ = 0;
  std::optional<std::uint64_t> ratio_first_step_, escape_first_step_, separation_step_;
  std::size_t escaped_ = 0, escaped_max_ = 0;
  Pieces last_{};
  std::size_t pieces_max_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace demcp
