// SPDX-License-Identifier: MIT
// The one-line progress report of a run, e.g.
//   step 12000  strain 0.0312  stress 412.3 MPa  broken 1032  5.4e6 el-steps/s  ETA 0:41
// On a terminal it is one carriage-return line redrawn in place; into a file or pipe it is one plain
// line per update, so logs stay readable.
#pragma once
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace demcp {

// "m:ss" below an hour, "h:mm:ss" from one hour on, rounded to the nearest second; "--:--" when the
// duration is unknown (negative, NaN or infinite).
std::string format_duration(double seconds);

// A rate with two significant digits: "950", "1.2e3", "5.4e6".
std::string format_rate(double per_second);

// True when standard output is a terminal (isatty).
bool stdout_is_terminal();

class ProgressLine {
 public:
  using Fields = std::vector<std::pair<std::string, std::string>>;

  // elements: the work of one step, so the rate reads in el-steps/s. clock: seconds on a monotonic
  // clock (std::chrono::steady_clock by default).
  ProgressLine(double elements, bool is_terminal, bool quiet, std::ostream& out,
               std::function<double()> clock = {});

  // Reports `step` with `fraction_done` in [0, 1] and caller-formatted (label, value) fields. The rate
  // is the steps since the first update times `elements` over the wall time since then; the ETA is the
  // fraction left at the pace of the fraction done since then (a restarted run starts at its own step
  // and fraction). On a terminal it prints at most every 0.5 s (the
  // latest suppressed update is drawn by finish()); otherwise every call prints one line.
  void update(std::int64_t step, double fraction_done, const Fields& fields);

  // Ends the line on a terminal (after drawing a suppressed last update); nothing otherwise.
  void finish();

 private:
  std::string format(std::int64_t step, double fraction_done, const Fields& fields, double now) const;
  void draw(const std::string& line);

  double elements_;
  bool is_terminal_;
  bool quiet_;
  std::ostream& out_;
  std::function<double()> clock_;
  bool started_ = false;
  double t0_ = 0.0;
  double f0_ = 0.0;
  std::int64_t step0_ = 0;
  double last_print_ = 0.0;
  bool printed_ = false;
  std::string pending_;
  std::size_t drawn_length_ = 0;
};

}  // namespace demcp
