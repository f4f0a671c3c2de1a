// SPDX-License-Identifier: MIT
// demcp run (a tensile test, or its resumption) and demcp bench (the standard throughput problem).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "demcp/simulation/bench.hpp"
#include "demcp/simulation/tensile_run.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/output_files.hpp"

namespace demcp::cli {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  CommonArgs common;
  std::int64_t max_steps = 0;
  std::int64_t seed = -1;  // < 0: the configuration's
  std::string resume;
  std::int64_t checkpoint_every = -1;
};

// A run never overwrites an earlier one: an explicit --out must be new or empty (checked here to
// fail before the set-up; run_tensile_test claims it atomically), results/<name> is numbered.
fs::path output_dir(const CommonArgs& a, const Config& c) {
  const std::string& name = c.get_string("name");
  const std::string problem = run_name_problem(name);
  c.require(problem.empty(), "name", problem + "; results go to results/<name>/, which must stay inside results/");
  if (a.out.empty()) return fs::path("results") / name;
  const fs::path out = a.out;
  if (fs::exists(out) && !fs::is_empty(out))
    throw InputError("--out " + a.out + ": the folder already holds files; choose a new folder or remove it");
  return out;
}

RunOptions run_options(const RunArgs& r) {
  RunOptions o;
  o.quiet = r.common.quiet;
  o.threads = r.common.threads;
  o.max_steps = r.max_steps;
  o.checkpoint_every = r.checkpoint_every;
  return o;
}

int run(const RunArgs& r) {
  const CommonArgs& a = r.common;
  if (!r.resume.empty()) {
    if (!a.config.empty() || !a.sets.empty() || r.seed >= 0 || !a.out.empty())
      throw InputError("--resume " + r.resume + ": takes no CONFIG, --set, --seed or --out; the run continues with " +
                       r.resume + "/config.yaml in " + r.resume);
    RunOptions o = run_options(r);
    o.config_source = r.resume + "/config.yaml";
    resume_tensile_test(r.resume, o);
    return 0;
  }
  std::vector<std::string> extra;
  if (r.seed >= 0) extra.push_back("seed=" + std::to_string(r.seed));
  const Config c = load(a, extra);
  RunOptions o = run_options(r);
  o.out_dir = output_dir(a, c);
  o.numbered_out_dir = a.out.empty();
  o.config_source = a.config.empty() ? "built-in default (examples/default.yaml)" : a.config;
  run_tensile_test(c, o);
  return 0;
}

struct BenchArgs {
  CommonArgs common;
  BenchOptions options;
  bool json = false;
};

int bench(BenchArgs& b) {
  b.options.threads = b.common.threads;
  // With --out the figures are also kept, as bench.json (checked first: fail before the work).
  const fs::path file = b.common.out.empty() ? fs::path() : command_output_dir(b.common, "") / "bench.json";
  if (!file.empty()) check_result_file(file, {}, false, "bench: output");
  const BenchResult r = run_bench(b.options);
  std::cout << (b.json ? bench_json(r) : bench_text(r)) << "\n";
  if (!file.empty()) write_result(file, bench_json(r) + "\n", false);
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto r = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a tensile test (the built-in default without CONFIG)");
  add_common_options(cmd, r->common, kAll, "results/<name>/");
  cmd->add_option("--seed", r->seed, "Random seed (same as --set seed=S)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-steps", r->max_steps, "Stop after N time steps")->check(CLI::NonNegativeNumber);
  cmd->add_option("--resume", r->resume, "Continue the run in DIR from its latest checkpoint");
  cmd->add_option("--checkpoint-every", r->checkpoint_every, "Write a checkpoint every N steps (and at the end)")
      ->check(CLI::NonNegativeNumber);
  return {cmd, [r] { return run(*r); }};
}

Command add_bench_command(CLI::App& app) {
  auto b = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Time the standard problem: a bonded random packing under tension");
  add_common_options(cmd, b->common, kOutFolder, "none: the figures go to stdout only");
  cmd->add_option("--elements", b->options.elements, "Elements (default 50000)")->check(CLI::PositiveNumber);
  cmd->add_option("--steps", b->options.steps, "Timed steps (default 200)")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", b->json, "Print the figures as JSON");
  cmd->add_flag("--manybody", b->options.manybody, "Add the local-strain many-body term (its cost against pair-only)");
  return {cmd, [b] { return bench(*b); }};
}

}  // namespace demcp::cli
