// SPDX-License-Identifier: MIT
// The command line as a user meets it (README): bad input gives exit 2 and names the key;
// the built-in default equals examples/default.yaml; the same seed gives the same bits on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../support/cli.hpp"
#include "demcp/config/config.hpp"

namespace fs = std::filesystem;

using demcp::test::source_dir;

namespace {
using demcp::test::Result;

Result run(const std::string& args) { return demcp::test::run_demcp(args); }

fs::path scratch(const std::string& name) { return demcp::test::scratch_dir("cli_" + name); }

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  return demcp::test::write_text(dir, name, text);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Cli, UnknownKeyIsExitTwoNamingFileLineAndKey) {
  const fs::path d = scratch("unknown");
  const fs::path cfg = write(d, "bad.yaml", "bonds:\n  modulsu: 1e9\n");
  const Result r = run("run " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:2:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bonds.modulsu"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bonds.modulus"), std::string::npos) << r.output;  // the suggestion
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(Cli, WrongTypeIsExitTwo) {
  const fs::path d = scratch("type");
  const fs::path cfg = write(d, "bad.yaml", "loading:\n  velocity: fast\n");
  const Result r = run("run " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("loading.velocity"), std::string::npos) << r.output;
}

TEST(Cli, NegativeRadiusIsExitTwo) {
  const fs::path d = scratch("radius");
  const Result r = run("run --set packing.radius_min=-1e-4 --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("packing.radius_min"), std::string::npos) << r.output;
}

TEST(Cli, MissingPackingFileIsExitTwo) {
  const fs::path d = scratch("file");
  const Result r = run("run --set packing.type=file --set packing.file=" + (d / "nowhere.txt").string() +
                       " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("packing.file"), std::string::npos) << r.output;
}

TEST(Cli, ExistingOutputFolderIsNeverOverwritten) {
  const fs::path d = scratch("exists");
  write(d, "keep.txt", "earlier run");
  const Result r = run("run --max-steps 1 --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(read(d / "keep.txt"), "earlier run");
}

TEST(Cli, BuiltInDefaultIsExamplesDefaultYaml) {
  const demcp::Config builtin = demcp::default_config({});
  const demcp::Config file = demcp::load_config((source_dir() / "examples" / "default.yaml").string(), {});
  EXPECT_EQ(demcp::config_hash(builtin), demcp::config_hash(file));
}

TEST(Cli, EveryExampleConfigRuns) {
  // examples/ is documented as runnable as it is: each config validates, assembles and steps.
  int count = 0;
  for (const auto& f : fs::recursive_directory_iterator(source_dir() / "examples")) {
    if (f.path().extension() != ".yaml") continue;
    ++count;
    const fs::path d = scratch("example_" + f.path().stem().string());
    const Result r = run("run " + f.path().string() + " --quiet --max-steps 20 --set output.vtk=false"
                         " --set output.plot=false --out " + (d / "run").string());
    EXPECT_EQ(r.code, 0) << f.path() << "\n" << r.output;
  }
  EXPECT_GE(count, 9);
}

namespace {
// Runs `common` on 1 and on 2 threads and expects the same CSV, bit for bit; returns the 2-thread summary.
std::string expect_same_bits_on_one_and_two_threads(const std::string& name, const std::string& common) {
  const fs::path d = scratch(name);
  const Result one = run("run" + common + " --threads 1 --out " + (d / "t1").string());
  const Result two = run("run" + common + " --threads 2 --out " + (d / "t2").string());
  EXPECT_EQ(one.code, 0) << one.output;
  EXPECT_EQ(two.code, 0) << two.output;
  const std::string a = read(d / "t1" / "stress_strain.csv"), b = read(d / "t2" / "stress_strain.csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 10);
  EXPECT_EQ(a, b);
  // Large enough that the loops really run on two threads (they go parallel above 4 096 items).
  const std::string summary = read(d / "t2" / "summary.json");
  const auto at = summary.find("\"n_elements\": ");
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) {
    EXPECT_GT(std::stol(summary.substr(at + 14)), 4096);
  }
  EXPECT_NE(summary.find("\"threads\": 2"), std::string::npos);
  return summary;
}

double summary_number(const std::string& summary, const std::string& key) {
  const auto at = summary.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  return std::strtod(summary.c_str() + at + key.size() + 4, nullptr);
}

// A cylinder of about 6 000 elements (above the size where the loops go parallel), 300 steps.
const std::string threads_run =
    " --quiet --max-steps 300 --set specimen.shape=cylinder --set specimen.gauge_diameter=6e-3"
    " --set specimen.gauge_length=12e-3 --set output.record_every=20 --set output.vtk=false --set output.plot=false";
}  // namespace

TEST(Cli, SameSeedSameBitsOnOneAndTwoThreads) { expect_same_bits_on_one_and_two_threads("threads", threads_run); }

namespace {
// Rewiring every 10 steps, with bonds weak in shear and grips four times faster, so that pairs slide
// into the bonding gap within the few hundred steps of these runs.
const std::string rewiring =
    " --set bonds.rewiring=true --set bonds.rewiring_interval=10 --set bonds.shear_strength=0.3e9"
    " --set bonds.reform_limit=0.3 --set loading.velocity=20";
}  // namespace

TEST(Cli, SameBitsOnOneAndTwoThreadsWithRewiring) {
  const std::string summary = expect_same_bits_on_one_and_two_threads("threads_rewiring", threads_run + rewiring);
  EXPECT_GT(summary_number(summary, "bonds_created"), 0) << summary;
}

namespace {
const std::string small_run =
    " --quiet --set specimen.shape=cylinder --set specimen.gauge_diameter=3e-3 --set specimen.gauge_length=6e-3"
    " --set output.record_every=20 --set output.vtk_every=100 --set output.plot=false";

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

namespace {
// Runs 2N steps, versus N, checkpoint, resume for N more: the same CSV, final checkpoint and VTU series.
// Returns the folder holding both runs, whole/ and parts/.
fs::path expect_resume_bit_identical(const std::string& name, const std::string& options) {
  const fs::path d = scratch(name);
  const Result whole = run("run" + options + " --max-steps 400 --checkpoint-every 200 --out " + (d / "whole").string());
  EXPECT_EQ(whole.code, 0) << whole.output;
  const Result first = run("run" + options + " --max-steps 200 --out " + (d / "parts").string());
  EXPECT_EQ(first.code, 0) << first.output;
  const Result rest = run("run --quiet --resume " + (d / "parts").string() + " --max-steps 400");
  EXPECT_EQ(rest.code, 0) << rest.output;
  EXPECT_EQ(read(d / "whole" / "stress_strain.csv"), read(d / "parts" / "stress_strain.csv"));
  const std::string ckpt = "checkpoint/checkpoint_000000000400.bin";
  EXPECT_TRUE(fs::exists(d / "whole" / ckpt));
  EXPECT_EQ(file_bytes(d / "whole" / ckpt), file_bytes(d / "parts" / ckpt));  // the whole final state
  // The VTU series lists each frame once, in order.
  const std::string pvd = read(d / "parts" / "vtk" / "series.pvd");
  EXPECT_EQ(pvd, read(d / "whole" / "vtk" / "series.pvd"));
  return d;
}

// The value in column `column` of the CSV row of step `step` (NaN if there is none).
double csv_value_at_step(const std::string& csv, int step, const std::string& column) {
  std::stringstream lines(csv);
  std::string line, cell;
  std::getline(lines, line);
  std::stringstream header(line);
  int index = 0, wanted = -1;
  while (std::getline(header, cell, ',')) {
    if (cell == column) wanted = index;
    ++index;
  }
  while (std::getline(lines, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (wanted >= 0 && !cells.empty() && std::stol(cells[0]) == step) return std::stod(cells.at(static_cast<std::size_t>(wanted)));
  }
  return NAN;
}
}  // namespace

TEST(Cli, ResumeContinuesBitIdentically) { expect_resume_bit_identical("resume", small_run); }

TEST(Cli, ResumeWithRewiringContinuesBitIdentically) {
  // Bonds created before the checkpoint travel in it; more are created after the resume. Rewiring makes
  // only a few bonds in this small pull; seed 3's packing makes some on both sides of step 200.
  const fs::path d = expect_resume_bit_identical("resume_rewiring", small_run + rewiring + " --seed 3");
  const double at_checkpoint = csv_value_at_step(read(d / "parts" / "stress_strain.csv"), 200, "bonds_created");
  EXPECT_GT(at_checkpoint, 0);
  EXPECT_GT(summary_number(read(d / "parts" / "summary.json"), "bonds_created"), at_checkpoint);
}

TEST(Cli, KilledRunResumesToTheSameResult) {
  const fs::path d = scratch("kill");
  const Result reference = run("run" + small_run + " --max-steps 3000 --out " + (d / "reference").string());
  ASSERT_EQ(reference.code, 0) << reference.output;
  const std::string exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = exe + " run" + small_run + " --max-steps 3000 --checkpoint-every 100 --out " +
                            (d / "killed").string() + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it with SIGKILL once it has written two checkpoints, mid-run.
  const fs::path ckpt_dir = d / "killed" / "checkpoint";
  for (int wait = 0; wait < 6000; ++wait) {
    if (fs::exists(ckpt_dir / "checkpoint_000000000200.bin")) break;
    usleep(10000);
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  // What was written parses: every CSV row is complete.
  const std::string partial = read(d / "killed" / "stress_strain.csv");
  std::stringstream lines(partial);
  std::string line;
  std::getline(lines, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  while (std::getline(lines, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  const Result resumed = run("run --quiet --resume " + (d / "killed").string() + " --max-steps 3000");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(read(d / "killed" / "stress_strain.csv"), read(d / "reference" / "stress_strain.csv"));
}

TEST(Cli, CorruptCheckpointIsRefusedWithExitTwo) {
  const fs::path d = scratch("corrupt");
  const Result first = run("run" + small_run + " --max-steps 40 --out " + (d / "run").string());
  ASSERT_EQ(first.code, 0) << first.output;
  const fs::path ckpt = d / "run" / "checkpoint" / "checkpoint_000000000040.bin";
  ASSERT_TRUE(fs::exists(ckpt));
  fs::resize_file(ckpt, fs::file_size(ckpt) / 2);
  const Result r = run("run --resume " + (d / "run").string() + " --max-steps 80");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;
}

TEST(Cli, ManyBodyFitThenElasticReproducesTheTargetAndIsStable) {
  // Al (HL): C12 = 61.3 > C44 = 28.5 GPa, out of any pair model's reach (docs/derivations.md §1.4).
  const fs::path dir = scratch("mbfit");
  const Result fit = run("fit --model manybody --material al --out " + (dir / "fit").string());
  ASSERT_EQ(fit.code, 0) << fit.output;
  const nlohmann::json j = nlohmann::json::parse(read(dir / "fit" / "fit.json"));
  EXPECT_EQ(j["model"], "manybody");
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_TRUE(j["stability"]["stable"].get<bool>());
  // The parameters, as --set takes them, give the same crystal to `demcp elastic`.
  std::string sets;
  for (const auto& [key, value] : j["parameters"].items())
    sets += " --set " + key + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
  const Result elastic = run("elastic --check-stability --out " + (dir / "elastic").string() + sets);
  ASSERT_EQ(elastic.code, 0) << elastic.output;
  EXPECT_NE(elastic.output.find("STABLE"), std::string::npos) << elastic.output;
  const nlohmann::json c = nlohmann::json::parse(read(dir / "elastic" / "stiffness.json"));
  EXPECT_NEAR(c["C11_Pa"].get<double>(), 108.2e9, 0.02 * 108.2e9);
  EXPECT_NEAR(c["C12_Pa"].get<double>(), 61.3e9, 0.02 * 61.3e9);
  EXPECT_NEAR(c["C44_Pa"].get<double>(), 28.5e9, 0.02 * 28.5e9);
  EXPECT_TRUE(c["stable"].get<bool>());
  EXPECT_GT(c["born_min_eigenvalue_Pa"].get<double>(), 0.0);
}

TEST(Cli, ManyBodyFitRefusesAnUnstableTarget) {
  const Result r = run("fit --model manybody --C11 100 --C12 120 --C44 30 --out " + scratch("mbbad").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not a stable cubic crystal"), std::string::npos) << r.output;
}

// The critical step of the small run's specimen, from a one-step run into dir/probe.
double small_run_critical_step(const fs::path& dir) {
  const Result probe = run("run" + small_run + " --max-steps 1 --out " + (dir / "probe").string());
  EXPECT_EQ(probe.code, 0) << probe.output;
  return summary_number(read(dir / "probe" / "summary.json"), "critical_dt_s");
}

std::string timestep_setting(double dt) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " --set dynamics.timestep=%.17g", dt);
  return buf;
}

TEST(Cli, TimestepAboveTheCriticalStepIsRefusedUnlessForced) {
  // The critical step of this specimen, from a one-step run; central differences are stable below it
  // and grow without bound above it (docs/derivations.md §6, tested on a chain by Integrator.T7).
  const fs::path d = scratch("timestep");
  const double critical = small_run_critical_step(d);
  ASSERT_GT(critical, 0);
  const auto dt = timestep_setting;
  const Result below = run("run" + small_run + " --max-steps 200" + dt(0.9 * critical) + " --out " + (d / "below").string());
  EXPECT_EQ(below.code, 0) << below.output;
  EXPECT_EQ(below.output.find("warning: dynamics.timestep"), std::string::npos) << below.output;
  const Result refused = run("run" + small_run + " --max-steps 200" + dt(10 * critical) + " --out " + (d / "refused").string());
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("dynamics.timestep"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("dynamics.allow_unstable_timestep"), std::string::npos) << refused.output;
  const Result forced = run("run" + small_run + " --max-steps 2000" + dt(10 * critical) +
                            " --set dynamics.allow_unstable_timestep=true --out " + (d / "forced").string());
  EXPECT_NE(forced.output.find("warning: dynamics.timestep"), std::string::npos) << forced.output;
  // It blows up, and says so with exit 3: a non-finite state, or (when the exploding bonds all break
  // before anything overflows) energy from nowhere or elements flung out of the domain.
  EXPECT_EQ(forced.code, 3) << forced.output;
  EXPECT_NE(forced.output.find("numerical failure at step "), std::string::npos) << forced.output;
}

TEST(Cli, BlowUpIsExitThreeNamingStepAndElementAndOutputsStayValid) {
  // Unbreakable bonds and 10 × the critical step: velocity Verlet grows without bound above it
  // (docs/derivations.md §8 T7), so the state overflows; the run must stop with exit 3 naming the step and
  // the element, and the CSV written so far must still parse (whole rows under its header).
  const fs::path d = scratch("blowup");
  const double critical = small_run_critical_step(d);
  ASSERT_GT(critical, 0);
  const Result r = run("run" + small_run + timestep_setting(10 * critical) +
                       " --max-steps 5000 --set dynamics.allow_unstable_timestep=true --set bonds.break_in_tension=false"
                       " --set bonds.break_in_shear=false --out " + (d / "run").string());
  ASSERT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("numerical failure at step "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": element "), std::string::npos) << r.output;
  std::istringstream csv(read(d / "run" / "stress_strain.csv"));
  std::string header, line;
  ASSERT_TRUE(std::getline(csv, header));
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
    ++rows;
  }
  EXPECT_GT(rows, 0);
}

TEST(Cli, BrittleSpecimenSeparatesIntoPiecesAndTheRunSaysSo) {
  // Without reformation every broken bond stays broken; run until the stress is down to 2 % of its
  // peak: no intact path of bonds can join the grips any more, so the network is in >= 2 pieces.
  const fs::path d = scratch("pieces");
  const Result r = run("run" + small_run + " --set bonds.reform=false --set loading.fracture_drop=0.02 --out " +
                       (d / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string summary = read(d / "run" / "summary.json");
  EXPECT_NE(summary.find("\"fractured\": true"), std::string::npos);
  EXPECT_GE(summary_number(summary, "pieces"), 2);
  const double separated = summary_number(summary, "separation_step");
  EXPECT_GT(separated, 0);
  EXPECT_LE(separated, summary_number(summary, "steps"));
  EXPECT_LT(summary_number(summary, "largest_piece_elements"), summary_number(summary, "n_elements"));
  const std::string warning = "the specimen separated into";
  const auto at = r.output.find(warning);
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, at + 1), std::string::npos) << "warned more than once: " << r.output;
}
