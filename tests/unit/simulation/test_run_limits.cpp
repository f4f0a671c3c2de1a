// SPDX-License-Identifier: MIT
// The pure parts of how a run ends and resumes: the step budget, the fracture test, the blow-up
// bounds, which outputs a resume keeps, and the digest that ties a CSV to its checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <fmt/format.h>

#include "demcp/simulation/run_checks.hpp"
#include "demcp/simulation/run_limits.hpp"
#include "demcp/simulation/run_resume.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;

const StepBudgetInputs base{.max_strain = 0.1, .grip_gap0 = 0.02, .velocity = 5, .ramp_time = 1e-5, .dt = 1e-8};

TEST(StepBudget, IsThreeTimesTheStepsTheGripsNeed) {
  // Each grip moves v, so the gap grows 2v per second; the ramp costs half its time: 3 (2e-4 + 5e-6) / 1e-8.
  EXPECT_NEAR(static_cast<double>(step_budget(base).steps), 61500, 1);  // ceil of 61500 up to round-off
  EXPECT_TRUE(step_budget(base).problem.empty());
}

TEST(StepBudget, NoneForStillGripsNamingTheKeys) {
  StepBudgetInputs in = base;
  in.velocity = 0;
  const StepBudget b = step_budget(in);
  EXPECT_EQ(b.steps, 0);
  EXPECT_NE(b.problem.find("loading.velocity is 0"), std::string::npos) << b.problem;
  EXPECT_NE(b.problem.find("loading.max_steps"), std::string::npos) << b.problem;
}

TEST(StepBudget, NoneWhenItWouldExceedTheLimitOrIsNotANumber) {
  for (auto change : {+[](StepBudgetInputs& in) { in.dt = 1e-20; }, +[](StepBudgetInputs& in) { in.max_strain = 1e300; },
                      +[](StepBudgetInputs& in) { in.ramp_time = 1e300; }, +[](StepBudgetInputs& in) { in.velocity = 1e-300; },
                      +[](StepBudgetInputs& in) { in.dt = 0; }, +[](StepBudgetInputs& in) { in.dt = NAN; }}) {
    StepBudgetInputs in = base;
    change(in);
    const StepBudget b = step_budget(in);
    EXPECT_EQ(b.steps, 0);
    EXPECT_NE(b.problem.find("dynamics.safety_factor"), std::string::npos) << b.problem;
    EXPECT_NE(b.problem.find("loading.max_strain"), std::string::npos) << b.problem;
  }
  // Just inside the limit.
  StepBudgetInputs in = base;
  in.dt = 3 * (2e-4 + 5e-6) / max_budget_steps;
  EXPECT_GT(step_budget(in).steps, 0);
}

TEST(Fracture, NeedsADropBelowTheFractionOfAPeakAboveTheFloor) {
  const double floor = fracture_floor(200e9);
  EXPECT_DOUBLE_EQ(floor, 2e5);
  EXPECT_TRUE(fracture_seen(0.2e9, 1e9, 0.3, floor, 10));
  EXPECT_FALSE(fracture_seen(0.4e9, 1e9, 0.3, floor, 10));  // not below 30 % of the peak
  EXPECT_FALSE(fracture_seen(0.2e9, 1e9, 0.3, floor, 2));   // too few records for a peak and a drop
  // Round-off of an unloaded specimen (about 1e-6 Pa) is no peak, whatever its sign changes.
  EXPECT_FALSE(fracture_seen(-2e-7, 8.7e-7, 0.3, floor, 100));
}

BlowUpInputs physical() {
  return {.elements = 1000, .escaped = 0, .kinetic_energy_free = 0.01, .grip_work = 0.5, .energy_floor = 1e-9,
          .extensometer_elongation = 1e-4, .grip_elongation = 2e-4, .grip_gap0 = 0.01};
}

TEST(BlowUp, APhysicalRecordPasses) { EXPECT_EQ(blow_up(physical()), ""); }

TEST(BlowUp, EscapedElementsBeyondOnePercent) {
  BlowUpInputs in = physical();
  in.escaped = 10;
  EXPECT_EQ(blow_up(in), "");
  in.escaped = 11;
  EXPECT_NE(blow_up(in).find("11 of 1000 elements left the domain"), std::string::npos) << blow_up(in);
}

TEST(BlowUp, KineticEnergyBeyondTenTimesTheGripsWork) {
  BlowUpInputs in = physical();
  in.kinetic_energy_free = 10 * 0.5;
  EXPECT_EQ(blow_up(in), "");  // the floor leaves exactly ten times the work
  in.kinetic_energy_free = 5.01;
  EXPECT_NE(blow_up(in).find("kinetic energy"), std::string::npos);
  in.kinetic_energy_free = NAN;
  EXPECT_NE(blow_up(in).find("kinetic energy"), std::string::npos);
  // Grips that did no work: only the floor.
  in.grip_work = 0;
  in.kinetic_energy_free = 0.9e-9;
  EXPECT_EQ(blow_up(in), "");
  in.kinetic_energy_free = 1.1e-9;
  EXPECT_NE(blow_up(in), "");
}

TEST(BlowUp, AnExtensometerLongerThanTheGripsAllowOrShortened) {
  BlowUpInputs in = physical();
  in.extensometer_elongation = 2e-4 + 0.1 * 0.01 * 0.99;
  EXPECT_EQ(blow_up(in), "");
  in.extensometer_elongation = 2e-4 + 0.1 * 0.01 * 1.01;
  EXPECT_NE(blow_up(in).find("extensometer"), std::string::npos);
  in.extensometer_elongation = -0.1 * 0.01 * 1.01;
  EXPECT_NE(blow_up(in).find("extensometer"), std::string::npos);
  in.extensometer_elongation = NAN;
  EXPECT_NE(blow_up(in).find("extensometer"), std::string::npos);
}

TEST(ResumeKeeps, TheLastOutputOnItsScheduleUpToTheStop) {
  EXPECT_EQ(kept_output_step(160, 20), 160u);
  EXPECT_EQ(kept_output_step(150, 20), 149u);  // the stop's own row at 150 goes, 140 stays
  EXPECT_EQ(kept_output_step(150, 0), 149u);   // frames only first and last: the stop's last goes
  EXPECT_EQ(kept_output_step(0, 0), 0u);
}

TEST(RowDigest, DependsOnEveryValueAndTheOrderAndCountsEveryNanAlike) {
  const std::vector<double> a{0, 1.5, -0.0}, b{0, 1.5, 0.0}, c{1.5, 0, -0.0};
  RowDigest da, db, dc, daa;
  da.add(a);
  db.add(b);
  dc.add(c);
  daa.add(a);
  daa.add(a);
  EXPECT_NE(da.value(), db.value());
  EXPECT_NE(da.value(), dc.value());
  EXPECT_NE(da.value(), daa.value());
  RowDigest n1, n2;
  n1.add(std::vector<double>{std::nan("1")});
  n2.add(std::vector<double>{-std::nan("2")});
  EXPECT_EQ(n1.value(), n2.value());
}

TEST(StressStrainRecord, EachColumnIsItsOwnMemberAndOldColumnsKeepTheirPlaces) {
  // The columns files written before lateral_strain have, in their order: scripts read them by name,
  // but a reader by position must still find them where they were.
  const std::vector<std::string> before = {
      "step", "time_s", "strain", "grip_strain", "stress_Pa", "bonds_intact", "bonds_broken_total",
      "bonds_reformed_total", "kinetic_energy_J", "unbalanced_force_ratio", "bonds_broken_tension",
      "bonds_broken_shear", "bonds_failed_permanently", "bonds_created", "kinetic_energy_free_J"};
  const std::vector<std::string> header = stress_strain_header();
  ASSERT_EQ(header.size(), before.size() + 1);
  EXPECT_TRUE(std::equal(before.begin(), before.end(), header.begin()));
  EXPECT_EQ(header.back(), "lateral_strain");
  // Distinct values survive the trip through the table: no two columns share a member.
  std::vector<double> values;
  for (std::size_t k = 0; k < header.size(); ++k) values.push_back(static_cast<double>(k) + 0.5);
  const StressStrainValues back = values_of(row_of(values));
  EXPECT_TRUE(std::equal(values.begin(), values.end(), back.begin()));
  EXPECT_THROW(row_of(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(CurveSoFar, ReadsTheRowsUpToTheStepAsTheRunWroteThem) {
  const fs::path dir = fs::temp_directory_path() / ("demcp_curve_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path csv = dir / "c.csv";
  // Rows of the record's columns, written as %.17g does; value k of row r is r + k / 100 but for the
  // named columns, so that a column read from the wrong position shows.
  auto row = [](double step, double t, double strain, double stress) {
    std::vector<double> v;
    for (std::size_t k = 0; k < stress_strain_columns.size(); ++k) v.push_back(step + static_cast<double>(k) / 100);
    v[0] = step;
    v[1] = t;
    v[2] = strain;
    v[4] = stress;
    return v;
  };
  const std::vector<std::vector<double>> rows = {row(0, 0, 0, 0), row(20, 1e-7, 1e-4, 5e6), row(40, 2e-7, 2e-4, 9e6)};
  auto line = [](const std::vector<double>& v) {
    std::string text;
    for (double x : v) text += fmt::format("{}{:.17g}", text.empty() ? "" : ",", x);
    return text + "\n";
  };
  std::string header;
  for (const std::string& name : stress_strain_header()) header += fmt::format("{}{}", header.empty() ? "" : ",", name);
  std::ofstream(csv) << header << "\n" << line(rows[0]) << line(rows[1]) << line(rows[2]) << "60,3e";
  const CurveSoFar c = read_curve_so_far(csv, 40);
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_EQ(c.rows[2].stress_Pa, 9e6);
  EXPECT_EQ(c.rows[1].strain, 1e-4);
  EXPECT_EQ(c.rows[1].time_s, 1e-7);
  EXPECT_EQ(c.rows[2].lateral_strain, 40.15);
  RowDigest expected;
  for (const auto& r : rows) expected.add(r);
  EXPECT_EQ(c.digest.value(), expected.value());
  EXPECT_EQ(read_curve_so_far(csv, 20).rows.size(), 2u);
  std::ofstream(csv) << header << "\n0,0,0,x,0\n";
  EXPECT_THROW(read_curve_so_far(csv, 40), InputError);
  std::ofstream(csv) << header << "\n0,0,0,0\n";
  EXPECT_THROW(read_curve_so_far(csv, 40), InputError);
  fs::remove_all(dir);
}

TEST(RemoveFramesAfter, DeletesOnlyLaterFrames) {
  const fs::path dir = fs::temp_directory_path() / ("demcp_frames_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const char* name : {"frame_000100.vtu", "frame_000150.vtu", "frame_000200.vtu", "notes.txt", "frame_x.vtu"})
    std::ofstream(dir / name) << "x";
  remove_frames_after(dir, 149);
  EXPECT_TRUE(fs::exists(dir / "frame_000100.vtu"));
  EXPECT_FALSE(fs::exists(dir / "frame_000150.vtu"));
  EXPECT_FALSE(fs::exists(dir / "frame_000200.vtu"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "frame_x.vtu"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demcp
