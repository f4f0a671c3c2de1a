// SPDX-License-Identifier: MIT
// How `demcp run` ends (README, exit codes): 0 only when the run did what was asked and says which
// (summary.json stop_reason); 2 before the run for a configuration whose step budget cannot be
// computed or that never loads the specimen; 3 for a run that blows up, naming the step and what.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "../support/cli.hpp"
#include "run_files.hpp"

namespace fs = std::filesystem;
using demcp::test::file_text;
using demcp::test::json_file;
using demcp::test::run_demcp;
using demcp::test::small_run;

TEST(RunOutcome, GripsThatNeverMoveWithoutAStepLimitAreExitTwoBeforeTheRun) {
  const fs::path d = demcp::test::scratch_dir("outcome_still");
  const auto r = run_demcp("run" + small_run + " --set loading.velocity=0 --out " + (d / "run").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("loading.velocity is 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--max-steps"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "run"));
}

TEST(RunOutcome, AStepBudgetBeyondTheLimitIsExitTwoNamingTheKeys) {
  // Inside every key's range, but three times the steps to max_strain are more than 1e10 (or overflow).
  const fs::path d = demcp::test::scratch_dir("outcome_budget");
  for (const std::string set : {"dynamics.safety_factor=1e-12", "loading.max_strain=1e300", "loading.ramp_time=1e300",
                                 "loading.velocity=1e-300"}) {
    const fs::path out = d / set.substr(0, set.find('='));
    const auto r = demcp::test::run_demcp_within(30, "run" + small_run + " --set " + set + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << set << "\n" << r.output;
    EXPECT_NE(r.output.find("steps, not 1 to 1e+10"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(set.substr(0, set.find('='))), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(RunOutcome, AnUnloadedSpecimenBoundedByMaxStepsIsNeitherFracturedNorAtItsStrainLimit) {
  const fs::path d = demcp::test::scratch_dir("outcome_unloaded");
  const auto r = run_demcp("run" + small_run + " --set loading.velocity=0 --max-steps 3000 --out " + (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = json_file(d / "run" / "summary.json");
  EXPECT_FALSE(j["fractured"].get<bool>());
  EXPECT_EQ(j["stop_reason"], "step_limit");
  EXPECT_TRUE(j["strain_at_fracture"].is_null());
  EXPECT_EQ(j["steps"], 3000);
  EXPECT_EQ(j["grip_work_J"], 0.0);  // the grips stood still
}

TEST(RunOutcome, EveryEndSaysWhichItIs) {
  const fs::path d = demcp::test::scratch_dir("outcome_reasons");
  const auto limited = run_demcp("run" + small_run + " --max-steps 150 --out " + (d / "limited").string());
  ASSERT_EQ(limited.code, 0) << limited.output;
  EXPECT_EQ(json_file(d / "limited" / "summary.json")["stop_reason"], "step_limit");
  const auto quiet_free = run_demcp("run" + small_run.substr(8) + " --max-steps 150 --out " + (d / "told").string());
  EXPECT_NE(quiet_free.output.find("stopped at the step limit (150)"), std::string::npos) << quiet_free.output;
  const auto strained = run_demcp("run" + small_run + " --set loading.max_strain=2e-4 --out " + (d / "strained").string());
  ASSERT_EQ(strained.code, 0) << strained.output;
  const auto s = json_file(d / "strained" / "summary.json");
  EXPECT_EQ(s["stop_reason"], "strain_limit");
  EXPECT_FALSE(s["fractured"].get<bool>());
  // The last row: extensometer or grip strain at 2e-4 or beyond.
  const auto rows = demcp::test::csv_rows(file_text(d / "strained" / "stress_strain.csv"));
  ASSERT_FALSE(rows.empty());
  std::stringstream last(rows.back());
  std::string step, time, strain, grip;
  std::getline(last, step, ',');
  std::getline(last, time, ',');
  std::getline(last, strain, ',');
  std::getline(last, grip, ',');
  EXPECT_GE(std::max(std::stod(strain), std::stod(grip)), 2e-4) << rows.back();
  const auto broke = run_demcp("run" + small_run + " --out " + (d / "broke").string());
  ASSERT_EQ(broke.code, 0) << broke.output;
  const auto b = json_file(d / "broke" / "summary.json");
  EXPECT_EQ(b["stop_reason"], "fractured");
  EXPECT_TRUE(b["fractured"].get<bool>());
  EXPECT_FALSE(b["strain_at_fracture"].is_null());
  EXPECT_GT(b["grip_work_J"].get<double>(), 0.0);  // the grips pulled
}

namespace {
demcp::test::Result run_demcp_within_small(const std::string& options, const fs::path& out) {
  return demcp::test::run_demcp_within(60, "run" + small_run + options + " --out " + out.string());
}

double critical_step(const fs::path& dir) {
  const auto probe = run_demcp("run" + small_run + " --max-steps 1 --out " + (dir / "probe").string());
  EXPECT_EQ(probe.code, 0) << probe.output;
  return json_file(dir / "probe" / "summary.json")["critical_dt_s"].get<double>();
}
}  // namespace

TEST(RunOutcome, ABlowUpIsExitThreeNamingTheStepAndWhatWentWrong) {
  // Above the critical step (ω_max dt > 2) the central-difference integrator is unstable: at 1.2
  // and 1.5 times it the bonds shatter and fling the fragments with energy no grip put in, at 3 times
  // it the elements fly out of the domain. Without the blow-up bounds each ended with exit 0 and a summary.
  const fs::path d = demcp::test::scratch_dir("outcome_blowup");
  const double critical = critical_step(d);
  ASSERT_GT(critical, 0);
  for (const auto& [factor, what] : {std::pair{1.2, "kinetic energy"}, std::pair{1.5, "kinetic energy"},
                                     std::pair{3.0, "left the domain"}}) {
    char dt[64];
    std::snprintf(dt, sizeof dt, "%.17g", factor * critical);
    const fs::path out = d / fs::path(dt).filename();
    const auto r = run_demcp("run" + small_run + " --max-steps 2000 --set dynamics.allow_unstable_timestep=true" +
                             " --set dynamics.timestep=" + dt + " --out " + out.string());
    EXPECT_EQ(r.code, 3) << factor << "\n" << r.output;
    EXPECT_NE(r.output.find("numerical failure at step "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    // What was written stays valid: whole rows under the header.
    const std::string csv = file_text(out / "stress_strain.csv");
    const auto columns = std::count(csv.begin(), csv.begin() + static_cast<long>(csv.find('\n')), ',');
    for (const auto& row : demcp::test::csv_rows(csv)) EXPECT_EQ(std::count(row.begin(), row.end(), ','), columns);
  }
}

TEST(RunOutcome, ViscousDampingBeyondItsExplicitLimitIsExitTwo) {
  // The mid-step velocity is scaled by 1 - c dt each step: from c dt = 2 on it grows (exit 2 before
  // the run); at c dt = 1.5, inside that limit but beyond what the bonds' stiffness leaves at half the
  // critical step (c dt < 2 - (omega dt)^2 / 2), the run blows up and says so (exit 3).
  const fs::path d = demcp::test::scratch_dir("outcome_viscous");
  const double dt = 0.5 * critical_step(d);  // the default safety factor
  ASSERT_GT(dt, 0);
  char c[64];
  std::snprintf(c, sizeof c, "%.17g", 2.05 / dt);
  const auto refused = run_demcp_within_small(" --max-steps 400 --set dynamics.viscous_damping=" + std::string(c), d / "refused");
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("dynamics.viscous_damping"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(d / "refused"));
  std::snprintf(c, sizeof c, "%.17g", 1.5 / dt);
  const auto unstable = run_demcp_within_small(" --max-steps 400 --set dynamics.viscous_damping=" + std::string(c), d / "unstable");
  EXPECT_EQ(unstable.code, 3) << unstable.output;
  EXPECT_NE(unstable.output.find("the run blew up"), std::string::npos) << unstable.output;
}

TEST(RunOutcome, AStableRunAtTheCriticalStepIsNoBlowUp) {
  // The bounds leave physical runs alone, also at the stability limit (safety factor 1) and for a
  // brittle specimen that breaks apart.
  const fs::path d = demcp::test::scratch_dir("outcome_stable");
  for (const std::string& set : {std::string(" --set dynamics.safety_factor=1"),
                                 std::string(" --set bonds.reform=false --set loading.fracture_drop=0.02")}) {
    const fs::path out = d / std::to_string(set.size());
    const auto r = run_demcp("run" + small_run + set + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << set << "\n" << r.output;
    EXPECT_EQ(json_file(out / "summary.json")["stop_reason"], "fractured") << set;
  }
}
