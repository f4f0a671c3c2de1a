// SPDX-License-Identifier: MIT
// Where results go: a run's name stays inside results/ (or is refused with exit 2 naming file, line
// and key); two runs started together never share a folder; `fields`, `elastic` and `fit` never
// write over their input, nor over an earlier result without --force; the temporary files a killed
// process left are removed at the next start in that folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/spawn.hpp"
#include "demcp/io/vtu_writer.hpp"

namespace fs = std::filesystem;
using demcp::test::demcp_binary;
using demcp::test::Result;
using demcp::test::run_argv;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = demcp::test::scratch_dir("outputs_" + name);
  fs::create_directories(dir / "work");
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// demcp with `args`, in `cwd`.
Result demcp_cli(std::vector<std::string> args, const fs::path& cwd = {}) {
  args.insert(args.begin(), demcp_binary());
  return run_argv(args, cwd);
}

// A small cylinder (about 1 700 elements) recorded every 20 steps, without frames or plot.
const std::vector<std::string> small_run = {
    "run", "--quiet", "--set", "specimen.shape=cylinder", "--set", "specimen.gauge_diameter=3e-3", "--set",
    "specimen.gauge_length=6e-3", "--set", "output.record_every=20", "--set", "output.vtk=false", "--set",
    "output.plot=false"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The pid of a process that has exited and been reaped: no longer alive.
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

std::size_t lines_starting_with(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

// Starts every argument list at once and waits for all of them.
std::vector<Result> run_together(const std::vector<std::vector<std::string>>& commands, const fs::path& cwd) {
  std::vector<std::pair<pid_t, int>> started;
  for (auto args : commands) {
    args.insert(args.begin(), demcp_binary());
    int fd = -1;
    const pid_t pid = demcp::test::start_argv(args, cwd, fd);
    started.emplace_back(pid, fd);
  }
  std::vector<Result> results;
  for (const auto& [pid, fd] : started) results.push_back(demcp::test::finish_argv(pid, fd));
  return results;
}

// What a single 40-step run of small_run writes: one header and the records of steps 0, 20 and 40.
void expect_one_runs_csv(const fs::path& dir) {
  const std::string csv = read(dir / "stress_strain.csv");
  EXPECT_EQ(lines_starting_with(csv, "step,"), 1u) << dir;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << dir << "\n" << csv;
}

}  // namespace

TEST(OutputFiles, NameOutsideResultsIsRefusedNamingFileLineAndKey) {
  const fs::path d = scratch("names");
  const fs::path work = d / "work";
  for (const std::string& name : {std::string("../escaped"), (d / "absolute").string(), std::string(""),
                                  std::string("a/b"), std::string(".."), std::string("."), std::string("tab\there"),
                                  std::string("new\\nline")}) {
    write(work / "cfg.yaml", "name: \"" + name + "\"\n");
    const Result r = demcp_cli({"run", "cfg.yaml", "--max-steps", "1", "--quiet"}, work);
    EXPECT_EQ(r.code, 2) << name << ": " << r.output;
    EXPECT_NE(r.output.find("cfg.yaml:1:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("key 'name'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(work / "results")) << name;
  }
  EXPECT_FALSE(fs::exists(work / "escaped"));
  EXPECT_FALSE(fs::exists(d / "absolute"));
  fs::remove_all(d);
}

TEST(OutputFiles, TwoRunsWithTheSameNameGoToTwoFolders) {
  const fs::path d = scratch("same_name");
  const auto run = with(small_run, {"--max-steps", "40", "--set", "name=twin"});
  const std::vector<Result> r = run_together({run, run}, d / "work");
  for (const Result& x : r) EXPECT_EQ(x.code, 0) << x.output;
  for (const fs::path& dir : {d / "work" / "results" / "twin", d / "work" / "results" / "twin-2"}) {
    EXPECT_TRUE(fs::exists(dir / "summary.json")) << dir;
    expect_one_runs_csv(dir);
  }
  fs::remove_all(d);
}

TEST(OutputFiles, TwoRunsWithTheSameOutFolderOneIsRefused) {
  const fs::path d = scratch("same_out");
  fs::create_directories(d / "empty");  // an empty folder may be taken, but by one run only
  for (const fs::path& out : {d / "new", d / "empty"}) {
    const auto run = with(small_run, {"--max-steps", "40", "--out", out.string()});
    const std::vector<Result> r = run_together({run, run}, d / "work");
    const int ok = (r[0].code == 0) + (r[1].code == 0), refused = (r[0].code == 2) + (r[1].code == 2);
    EXPECT_EQ(ok, 1) << r[0].output << "\n" << r[1].output;
    EXPECT_EQ(refused, 1) << r[0].output << "\n" << r[1].output;
    const std::string message = r[0].code == 2 ? r[0].output : r[1].output;
    EXPECT_NE(message.find(out.string()), std::string::npos) << message;
    expect_one_runs_csv(out);
  }
  fs::remove_all(d);
}

TEST(OutputFiles, ResumeRemovesTheTemporaryFilesOfAKilledRun) {
  const fs::path d = scratch("stale");
  const fs::path run = d / "run";
  ASSERT_EQ(demcp_cli(with(small_run, {"--max-steps", "40", "--out", run.string()})).code, 0);
  const std::string dead = std::to_string(dead_pid()), alive = std::to_string(getpid());
  const std::vector<fs::path> stale = {run / ("stress_strain.csv.tmp." + dead),
                                       run / "checkpoint" / ("checkpoint_000000000060.bin.tmp." + dead)};
  // A live process may be writing its temporary file; a name that only looks alike is not one.
  const std::vector<fs::path> kept = {run / ("summary.json.tmp." + alive), run / "notes.tmp.txt",
                                      run / "notes.tmp.12a"};
  for (const auto& p : stale) write(p, "half-written");
  for (const auto& p : kept) write(p, "someone else's");
  const Result r = demcp_cli({"run", "--quiet", "--resume", run.string(), "--max-steps", "60"});
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const auto& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  fs::remove_all(d);
}

TEST(OutputFiles, ElasticAndFitNeverReplaceAnEarlierResultOrTheirInput) {
  const fs::path d = scratch("results");
  // An earlier result stays as it was; the stale temporary file of a killed command goes.
  fs::create_directories(d / "elastic");
  write(d / "elastic" / "stiffness.json", "earlier");
  const fs::path stale = d / "elastic" / ("stiffness.json.tmp." + std::to_string(dead_pid()));
  write(stale, "half-written");
  const Result refused = demcp_cli({"elastic", "--out", (d / "elastic").string()});
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("stiffness.json"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(read(d / "elastic" / "stiffness.json"), "earlier");
  EXPECT_FALSE(fs::exists(stale));
  const Result forced = demcp_cli({"elastic", "--force", "--out", (d / "elastic").string()});
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_NE(read(d / "elastic" / "stiffness.json").find("C11_Pa"), std::string::npos);

  fs::create_directories(d / "fit");
  write(d / "fit" / "fit.json", "earlier");
  const Result fit = demcp_cli({"fit", "--material", "cu", "--out", (d / "fit").string()});
  EXPECT_EQ(fit.code, 2) << fit.output;
  EXPECT_NE(fit.output.find("fit.json"), std::string::npos) << fit.output;
  EXPECT_EQ(read(d / "fit" / "fit.json"), "earlier");

  // A config that is the output file itself (YAML reads JSON) is never replaced, even with --force.
  fs::create_directories(d / "self");
  write(d / "self" / "stiffness.json", "{\"seed\": 2}\n");
  for (const bool force : {false, true}) {
    std::vector<std::string> args = {"elastic", (d / "self" / "stiffness.json").string(), "--out",
                                     (d / "self" / "." / "").string()};
    if (force) args.push_back("--force");
    const Result self = demcp_cli(args);
    EXPECT_EQ(self.code, 2) << self.output;
    EXPECT_NE(self.output.find("input"), std::string::npos) << self.output;
    EXPECT_EQ(read(d / "self" / "stiffness.json"), "{\"seed\": 2}\n");
  }
  fs::remove_all(d);
}

namespace {
// A frame as `demcp run` writes it: a simple cubic block of n³ elements (spacing 1 m, radius 0.5 m)
// with its nearest-neighbour bonds, all intact; `stretch` scales x.
void write_cubic_frame(const fs::path& path, int n, double stretch) {
  std::vector<double> xyz;
  std::vector<std::int64_t> lines;
  const auto id = [n](int i, int j, int k) { return static_cast<std::int64_t>((i * n + j) * n + k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        xyz.insert(xyz.end(), {stretch * i, 1.0 * j, 1.0 * k});
        if (i + 1 < n) lines.insert(lines.end(), {id(i, j, k), id(i + 1, j, k)});
        if (j + 1 < n) lines.insert(lines.end(), {id(i, j, k), id(i, j + 1, k)});
        if (k + 1 < n) lines.insert(lines.end(), {id(i, j, k), id(i, j, k + 1)});
      }
  const std::size_t points = xyz.size() / 3, bonds = lines.size() / 2;
  const std::vector<double> r(points, 0.5);
  const std::vector<std::int32_t> state(bonds, 0);
  demcp::write_vtu(path, points, xyz.data(), {{"radius", 1, r.data()}}, {}, bonds, lines.data(), {},
                   {{"state", 1, state.data()}});
}
}  // namespace

TEST(OutputFiles, FieldsNeverReplacesItsInputsOrAnEarlierResult) {
  const fs::path d = scratch("fields");
  write_cubic_frame(d / "ref.vtu", 3, 1.0);
  write_cubic_frame(d / "cur.vtu", 3, 1.01);
  const std::string ref = read(d / "ref.vtu"), cur = read(d / "cur.vtu");
  const auto fields = [&](std::vector<std::string> more) {
    return demcp_cli(with({"fields", (d / "ref.vtu").string(), (d / "cur.vtu").string()}, more));
  };
  // REF or CUR as the output, however spelt, is refused, even with --force.
  for (const fs::path& out : {d / "ref.vtu", d / "." / "cur.vtu", d / "work" / ".." / "ref.vtu"})
    for (const bool force : {false, true}) {
      const Result r = fields(force ? std::vector<std::string>{"--force", "--out", out.string()}
                                    : std::vector<std::string>{"--out", out.string()});
      EXPECT_EQ(r.code, 2) << out << ": " << r.output;
      EXPECT_NE(r.output.find("input"), std::string::npos) << r.output;
    }
  EXPECT_EQ(read(d / "ref.vtu"), ref);
  EXPECT_EQ(read(d / "cur.vtu"), cur);
  // An earlier output is kept without --force and replaced with it; a stale temporary file goes.
  write(d / "out.vtu", "earlier");
  const fs::path stale = d / ("out.vtu.tmp." + std::to_string(dead_pid()));
  write(stale, "half-written");
  const Result kept = fields({"--out", (d / "out.vtu").string()});
  EXPECT_EQ(kept.code, 2) << kept.output;
  EXPECT_NE(kept.output.find("--force"), std::string::npos) << kept.output;
  EXPECT_EQ(read(d / "out.vtu"), "earlier");
  EXPECT_FALSE(fs::exists(stale));
  const Result forced = fields({"--force", "--out", (d / "out.vtu").string()});
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_NE(read(d / "out.vtu").find("d2min"), std::string::npos);
  // The default output, beside CUR, is refused the second time.
  EXPECT_EQ(fields({}).code, 0);
  EXPECT_EQ(fields({}).code, 2);
  fs::remove_all(d);
}
