// SPDX-License-Identifier: MIT
// The demcp command line (INTERFACE.md): parses arguments, calls the library, maps errors to exit codes.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

#include "demcp/config/config.hpp"
#include "demcp/simulation/bench.hpp"
#include "demcp/simulation/tensile_run.hpp"
#include "demcp/util/error.hpp"

namespace fs = std::filesystem;
using namespace demcp;

namespace {

struct CommonArgs {
  std::string config;
  std::string out;
  std::vector<std::string> sets;
};

Config load(const CommonArgs& a, std::vector<std::string> extra_sets = {}) {
  std::vector<std::string> sets = a.sets;
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  return a.config.empty() ? default_config(sets) : load_config(a.config, sets);
}

// A run never overwrites an earlier one: an explicit --out must be new or empty.
fs::path output_dir(const CommonArgs& a, const Config& c) {
  if (a.out.empty()) return default_output_dir(c.get_string("name"));
  const fs::path out = a.out;
  if (fs::exists(out) && !fs::is_empty(out))
    throw InputError("--out " + a.out + ": the folder already holds files; choose a new folder or remove it");
  return out;
}

int run_command(const CommonArgs& a, bool quiet, int threads, std::int64_t max_steps, std::optional<std::int64_t> seed) {
  std::vector<std::string> extra;
  if (seed) extra.push_back("seed=" + std::to_string(*seed));
  const Config c = load(a, extra);
  RunOptions o;
  o.out_dir = output_dir(a, c);
  o.quiet = quiet;
  o.threads = threads;
  o.max_steps = max_steps;
  o.config_source = a.config.empty() ? "built-in default (examples/default.yaml)" : a.config;
  run_tensile_test(c, o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"demcp: bonded-particle DEM for the deformation and failure of metals"};
  app.set_version_flag("--version", std::string("demcp ") + DEMCP_VERSION);
  app.require_subcommand(1);

  CommonArgs run_args;
  bool quiet = false;
  int threads = 0;
  std::int64_t max_steps = 0;
  std::int64_t seed_value = -1;
  auto* run = app.add_subcommand("run", "Run a tensile test (the built-in default without CONFIG)");
  run->add_option("config", run_args.config, "YAML configuration file")->check(CLI::ExistingFile);
  run->add_option("--out", run_args.out, "Output folder (default results/<name>/)");
  run->add_option("--set", run_args.sets, "Override a key: --set loading.velocity=2.5");
  run->add_option("--threads", threads, "Threads (default: all cores)")->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", quiet, "No progress output");
  run->add_option("--seed", seed_value, "Random seed (same as --set seed=S)")->check(CLI::NonNegativeNumber);
  run->add_option("--max-steps", max_steps, "Stop after N time steps")->check(CLI::NonNegativeNumber);

  BenchOptions bench_opts;
  bool bench_json_out = false;
  auto* bench = app.add_subcommand("bench", "Time the standard problem: a bonded random packing under tension");
  bench->add_option("--elements", bench_opts.elements, "Elements (default 50000)")->check(CLI::PositiveNumber);
  bench->add_option("--steps", bench_opts.steps, "Timed steps (default 200)")->check(CLI::PositiveNumber);
  bench->add_option("--threads", bench_opts.threads, "Threads (default: all cores)")->check(CLI::NonNegativeNumber);
  bench->add_flag("--json", bench_json_out, "Print the figures as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  try {
    if (*run)
      return run_command(run_args, quiet, threads, max_steps,
                         seed_value >= 0 ? std::optional<std::int64_t>(seed_value) : std::nullopt);
    if (*bench) {
      const BenchResult r = run_bench(bench_opts);
      std::cout << (bench_json_out ? bench_json(r) : bench_text(r)) << "\n";
      return 0;
    }
  } catch (const InputError& e) {
    std::cerr << "demcp: error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::bad_input);
  } catch (const NumericalError& e) {
    std::cerr << "demcp: " << e.what() << "\n";
    return static_cast<int>(ExitCode::numerical);
  } catch (const std::exception& e) {
    std::cerr << "demcp: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::internal);
  }
  return 0;
}
