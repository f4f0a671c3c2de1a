// SPDX-License-Identifier: MIT
// The progress line: ETA = remaining fraction / (fraction done per second), carriage returns only on a
// terminal, and at most one redraw per 0.5 s there. A fake clock makes the times exact.
#include "demcp/io/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demcp {
namespace {

TEST(FormatDuration, MinutesSecondsBelowAnHourHoursFromThere) {
  EXPECT_EQ(format_duration(41.0), "0:41");
  EXPECT_EQ(format_duration(59.4), "0:59");
  EXPECT_EQ(format_duration(59.6), "1:00");
  EXPECT_EQ(format_duration(754.0), "12:34");
  EXPECT_EQ(format_duration(3599.4), "59:59");
  EXPECT_EQ(format_duration(3600.0), "1:00:00");
  EXPECT_EQ(format_duration(3725.0), "1:02:05");
  EXPECT_EQ(format_duration(100.0 * 3600 + 1), "100:00:01");
  EXPECT_EQ(format_duration(NAN), "--:--");
  EXPECT_EQ(format_duration(-1.0), "--:--");
  EXPECT_EQ(format_duration(INFINITY), "--:--");
}

TEST(FormatRate, TwoSignificantDigits) {
  EXPECT_EQ(format_rate(5.4e6), "5.4e6");
  EXPECT_EQ(format_rate(5.449e6), "5.4e6");
  EXPECT_EQ(format_rate(950.0), "950");
  EXPECT_EQ(format_rate(999.7), "1.0e3");
  EXPECT_EQ(format_rate(9.96e6), "1.0e7");
  EXPECT_EQ(format_rate(12345.0), "1.2e4");
}

struct FakeClock {
  double t = 0.0;
  std::function<double()> fn() {
    return [this] { return t; };
  }
};

const ProgressLine::Fields fields{{"strain", "0.0312"}, {"stress", "412.3 MPa"}, {"broken", "1032"}};

TEST(ProgressLine, PlainLinePerUpdateWithRateFromStepsAndEtaFromFractionDone) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(1000.0, false, false, out, clock.fn());
  clock.t = 10.0;
  p.update(12000, 0.2, fields);  // the reference point: no rate yet
  clock.t = 20.0;
  p.update(18000, 0.3, fields);  // 6000 steps of 1000 elements in 10 s; 0.1 of the run in 10 s, 0.7 left = 70 s
  clock.t = 20.1;
  p.update(18100, 0.3, fields);  // not rate-limited off a terminal; 6.1e6 / 10.1 s; 0.7 * 10.1 s / 0.1 = 70.7 s
  p.finish();
  EXPECT_EQ(out.str(),
            "step 12000  strain 0.0312  stress 412.3 MPa  broken 1032  -- el-steps/s  ETA --:--\n"
            "step 18000  strain 0.0312  stress 412.3 MPa  broken 1032  6.0e5 el-steps/s  ETA 1:10\n"
            "step 18100  strain 0.0312  stress 412.3 MPa  broken 1032  6.0e5 el-steps/s  ETA 1:11\n");
}

TEST(ProgressLine, TerminalRedrawsOneLineAtMostEveryHalfSecond) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(100.0, true, false, out, clock.fn());
  p.update(0, 0.0, {});
  clock.t = 0.2;
  p.update(1, 0.1, {});  // suppressed: 0.2 s after the last draw
  const std::string first = out.str();
  EXPECT_EQ(std::count(first.begin(), first.end(), '\r'), 1);
  clock.t = 0.5;
  p.update(2, 0.25, {});  // drawn: 2 * 100 / 0.5 s = 400 el-steps/s, 0.75 left at 0.5 s per 0.25 = 1.5 s
  clock.t = 0.9;
  p.update(3, 0.45, {});  // suppressed, drawn by finish
  const std::string before_finish = out.str();
  EXPECT_EQ(std::count(before_finish.begin(), before_finish.end(), '\n'), 0);
  p.finish();
  const std::string s = out.str();
  EXPECT_EQ(s,
            "\rstep 0  -- el-steps/s  ETA --:--"
            "\rstep 2  400 el-steps/s  ETA 0:02"  // as long as the line before: nothing to blank
            "\rstep 3  333 el-steps/s  ETA 0:01\n");  // 300 / 0.9 s
}

TEST(ProgressLine, TerminalBlanksTheRestOfALongerPreviousLine) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(1.0, true, false, out, clock.fn());
  p.update(0, 0.0, {{"note", "a long value"}});
  clock.t = 1.0;
  p.update(5, 0.5, {});
  p.finish();
  const std::string s = out.str();
  const std::size_t second = s.rfind('\r');
  const std::string first_line = s.substr(1, second - 1);
  const std::string second_line = s.substr(second + 1, s.size() - second - 2);
  const std::string expected = "step 5  5 el-steps/s  ETA 0:01";
  ASSERT_GT(first_line.size(), expected.size());
  EXPECT_EQ(second_line, expected + std::string(first_line.size() - expected.size(), ' '));
}

TEST(ProgressLine, QuietPrintsNothing) {
  std::ostringstream out;
  FakeClock clock;
  ProgressLine p(1.0, true, true, out, clock.fn());
  p.update(1, 0.5, fields);
  p.finish();
  ProgressLine q(1.0, false, true, out, clock.fn());
  q.update(1, 0.5, fields);
  q.finish();
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace demcp
