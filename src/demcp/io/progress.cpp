// SPDX-License-Identifier: MIT
#include "demcp/io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>

namespace demcp {
namespace {

// Redraws on a terminal no faster than a reader can follow, and cheap for a fast run.
constexpr double terminal_interval_s = 0.5;

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const auto total = static_cast<long long>(std::llround(seconds));
  const long long h = total / 3600;
  const long long m = (total / 60) % 60;
  const long long s = total % 60;
  return h > 0 ? fmt::format("{}:{:02d}:{:02d}", h, m, s) : fmt::format("{}:{:02d}", m, s);
}

std::string format_rate(double per_second) {
  if (!std::isfinite(per_second) || per_second < 0.0) return "--";
  if (per_second < 999.5) return fmt::format("{:.0f}", per_second);
  // Two significant digits as mantissa and power of ten; rounding may carry into the next decade.
  int exponent = static_cast<int>(std::floor(std::log10(per_second)));
  double mantissa = std::round(per_second / std::pow(10.0, exponent) * 10.0) / 10.0;
  if (mantissa >= 10.0) {
    mantissa /= 10.0;
    ++exponent;
  }
  return fmt::format("{:.1f}e{}", mantissa, exponent);
}

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }

ProgressLine::ProgressLine(double elements, bool is_terminal, bool quiet, std::ostream& out,
                           std::function<double()> clock)
    : elements_(elements), is_terminal_(is_terminal), quiet_(quiet), out_(out),
      clock_(clock ? std::move(clock) : std::function<double()>(steady_seconds)) {}

std::string ProgressLine::format(std::int64_t step, double fraction_done, const Fields& fields, double now) const {
  std::string line = fmt::format("step {}", step);
  for (const auto& [label, value] : fields) line += fmt::format("  {} {}", label, value);
  const double elapsed = now - t0_;
  const double progressed = fraction_done - f0_;
  const double rate = elapsed > 0.0 && step > step0_ ? static_cast<double>(step - step0_) * elements_ / elapsed : NAN;
  const double eta = elapsed > 0.0 && progressed > 0.0 ? (1.0 - fraction_done) * elapsed / progressed : NAN;
  line += fmt::format("  {} el-steps/s  ETA {}", format_rate(rate), format_duration(eta));
  return line;
}

void ProgressLine::draw(const std::string& line) {
  if (is_terminal_) {
    // Blank out what is left of a longer previous line.
    const std::size_t pad = drawn_length_ > line.size() ? drawn_length_ - line.size() : 0;
    out_ << '\r' << line << std::string(pad, ' ');
    drawn_length_ = line.size();
  } else {
    out_ << line << '\n';
  }
  out_.flush();
  printed_ = true;
}

void ProgressLine::update(std::int64_t step, double fraction_done, const Fields& fields) {
  if (quiet_) return;
  const double now = clock_();
  if (!started_) {
    started_ = true;
    t0_ = now;
    f0_ = fraction_done;
    step0_ = step;
  }
  const std::string line = format(step, fraction_done, fields, now);
  if (is_terminal_ && printed_ && now - last_print_ < terminal_interval_s) {
    pending_ = line;
    return;
  }
  pending_.clear();
  last_print_ = now;
  draw(line);
}

void ProgressLine::finish() {
  if (quiet_ || !is_terminal_) return;
  if (!pending_.empty()) draw(pending_);
  pending_.clear();
  if (printed_) out_ << '\n' << std::flush;
  printed_ = false;
  drawn_length_ = 0;
}

}  // namespace demcp
