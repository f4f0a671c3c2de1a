// SPDX-License-Identifier: MIT
// The demcp command line (README): parses arguments, calls the library, maps errors to exit codes.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include "demcp/backend/threads.hpp"
#include "demcp/config/config.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/simulation/bench.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/simulation/frame_fields.hpp"
#include "demcp/simulation/tensile_run.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/output_files.hpp"
#include "demcp/util/process.hpp"
#include "texture_command.hpp"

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

int run_command(const CommonArgs& a, bool quiet, int threads, std::int64_t max_steps, std::optional<std::int64_t> seed,
                const std::string& resume, std::int64_t checkpoint_every) {
  if (!resume.empty()) {
    if (!a.config.empty() || !a.sets.empty() || seed || !a.out.empty())
      throw InputError("--resume " + resume + ": takes no CONFIG, --set, --seed or --out; the run continues with " + resume +
                       "/config.yaml in " + resume);
    RunOptions o;
    o.quiet = quiet;
    o.threads = threads;
    o.max_steps = max_steps;
    o.checkpoint_every = checkpoint_every;
    o.config_source = resume + "/config.yaml";
    resume_tensile_test(resume, o);
    return 0;
  }
  std::vector<std::string> extra;
  if (seed) extra.push_back("seed=" + std::to_string(*seed));
  const Config c = load(a, extra);
  RunOptions o;
  o.out_dir = output_dir(a, c);
  o.numbered_out_dir = a.out.empty();
  o.quiet = quiet;
  o.threads = threads;
  o.max_steps = max_steps;
  o.config_source = a.config.empty() ? "built-in default (examples/default.yaml)" : a.config;
  o.checkpoint_every = checkpoint_every;
  run_tensile_test(c, o);
  return 0;
}

struct TargetArgs {
  std::string material;
  double C11 = 0, C12 = 0, C44 = 0;  // GPa
  std::optional<CubicTarget> target() const {
    if (!material.empty()) return material_constants(material);
    if (C11 != 0 || C12 != 0 || C44 != 0) return CubicTarget{C11 * 1e9, C12 * 1e9, C44 * 1e9};
    return std::nullopt;
  }
};

void add_target_options(CLI::App* cmd, TargetArgs& t) {
  cmd->add_option("--material", t.material, "Target material id of data/cubic_elastic_constants.csv");
  cmd->add_option("--C11", t.C11, "Target C11 (GPa)");
  cmd->add_option("--C12", t.C12, "Target C12 (GPa)");
  cmd->add_option("--C44", t.C44, "Target C44 (GPa)");
}

fs::path command_output_dir(const CommonArgs& a, const std::string& fallback) {
  const fs::path out = a.out.empty() ? fs::path("results") / fallback : fs::path(a.out);
  fs::create_directories(out);
  return out;
}

// An earlier result is replaced only with --force; the check before the work fails fast, the
// exclusive write at the end holds against a command started at the same time. Temporary files a
// killed command left for `path` go first.
void check_result_file(const fs::path& path, const std::vector<fs::path>& inputs, bool force, const std::string& what) {
  remove_stale_temp_files_of(path);
  check_output_file(path, inputs, force, what);
}

void write_result(const fs::path& path, const std::string& content, bool force) {
  if (force) write_file_atomically(path, content);
  else write_new_file_atomically(path, content);
}

}  // namespace

int main(int argc, char** argv) {
  threads::make_idle_threads_passive(argv);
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
  const std::string threads_help =
      fmt::format("Threads (default: one per {} elements, up to all cores)", threads::elements_per_thread);
  run->add_option("--threads", threads, threads_help)->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet", quiet, "No progress output");
  run->add_option("--seed", seed_value, "Random seed (same as --set seed=S)")->check(CLI::NonNegativeNumber);
  run->add_option("--max-steps", max_steps, "Stop after N time steps")->check(CLI::NonNegativeNumber);
  std::string resume_dir;
  std::int64_t checkpoint_every = -1;
  run->add_option("--resume", resume_dir, "Continue the run in DIR from its latest checkpoint");
  run->add_option("--checkpoint-every", checkpoint_every, "Write a checkpoint every N steps (and at the end)")
      ->check(CLI::NonNegativeNumber);

  BenchOptions bench_opts;
  bool bench_json_out = false;
  auto* bench = app.add_subcommand("bench", "Time the standard problem: a bonded random packing under tension");
  bench->add_option("--elements", bench_opts.elements, "Elements (default 50000)")->check(CLI::PositiveNumber);
  bench->add_option("--steps", bench_opts.steps, "Timed steps (default 200)")->check(CLI::PositiveNumber);
  bench->add_option("--threads", bench_opts.threads, threads_help)->check(CLI::NonNegativeNumber);
  bench->add_flag("--json", bench_json_out, "Print the figures as JSON");
  bench->add_flag("--manybody", bench_opts.manybody, "Add the local-strain many-body term (its cost against pair-only)");

  CommonArgs elastic_args;
  TargetArgs elastic_target;
  auto* elastic = app.add_subcommand("elastic", "Measure the 6x6 stiffness of the config's material on a periodic cell");
  elastic->add_option("config", elastic_args.config, "YAML configuration file")->check(CLI::ExistingFile);
  elastic->add_option("--out", elastic_args.out, "Output folder (default results/elastic/)");
  elastic->add_option("--set", elastic_args.sets, "Override a key");
  add_target_options(elastic, elastic_target);
  bool elastic_force = false;
  elastic->add_flag("--force", elastic_force, "Replace an earlier stiffness.json in the output folder");
  bool check_stability_flag = false;
  elastic->add_flag("--check-stability", check_stability_flag,
                    "Also check stability: smallest eigenvalue of the mass-weighted Hessian and Born criterion");

  CommonArgs fit_args;
  TargetArgs fit_target;
  std::string fit_model = "pair";
  auto* fit = app.add_subcommand("fit", "Calibrate the bond stiffness distributions to cubic elastic constants");
  fit->add_option("--out", fit_args.out, "Output folder (default results/fit/)");
  fit->add_option("--set", fit_args.sets, "Override a key of the base configuration");
  fit->add_option("--model", fit_model, "pair: direction-dependent bonds only; manybody: plus the local-strain term")
      ->check(CLI::IsMember({"pair", "manybody"}));
  add_target_options(fit, fit_target);
  bool fit_force = false;
  fit->add_flag("--force", fit_force, "Replace an earlier fit.json in the output folder");

  CommonArgs map_args;
  auto* map = app.add_subcommand("map", "The (C12/C11, C44/C11) domain each stiffness distribution reaches");
  map->add_option("--out", map_args.out, "Output folder (default results/map/)");
  map->add_option("--set", map_args.sets, "Override a key of the base configuration");

  std::string fields_ref, fields_cur, fields_out;
  auto* fields = app.add_subcommand("fields", "D2min and cage strain between two saved frames (REF's intact bonds as cages)");
  fields->add_option("ref", fields_ref, "Reference frame (.vtu written by demcp run)")->required();
  fields->add_option("cur", fields_cur, "Current frame (.vtu of the same run)")->required();
  fields->add_option("--out", fields_out, "VTU to write (default: beside CUR, <CUR>_fields.vtu)");
  bool fields_force = false;
  fields->add_flag("--force", fields_force, "Replace an earlier output VTU (never REF or CUR)");

  const cli::TextureCommand texture = cli::add_texture_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  try {
    if (*run)
      return run_command(run_args, quiet, threads, max_steps,
                         seed_value >= 0 ? std::optional<std::int64_t>(seed_value) : std::nullopt, resume_dir,
                         checkpoint_every);
    if (*elastic) {
      const Config c = load(elastic_args);
      const fs::path out = command_output_dir(elastic_args, "elastic");
      std::vector<fs::path> inputs;
      if (!elastic_args.config.empty()) inputs.emplace_back(elastic_args.config);
      check_result_file(out / "stiffness.json", inputs, elastic_force, "elastic: output");
      const ElasticReport r = elastic_report(c, check_stability_flag);
      write_result(out / "stiffness.json", stiffness_json(r), elastic_force);
      std::cout << "C11 " << r.headline.C11 / 1e9 << " GPa, C12 " << r.headline.C12 / 1e9 << " GPa, C44 "
                << r.headline.C44 / 1e9 << " GPa (" << (r.crystal_frame ? "crystal" : "sample") << " frame), Zener "
                << r.headline.zener << ", K "
                << r.iso.K / 1e9 << " GPa, G " << r.iso.G / 1e9 << " GPa; " << (out / "stiffness.json").string() << "\n";
      if (r.stability)
        std::cout << (stable(r) ? "STABLE" : "UNSTABLE") << ": Hessian eigenvalues " << r.stability->lambda_min
                  << " to " << r.stability->lambda_max << " 1/s^2 (" << r.stability->iterations
                  << " Lanczos steps), smallest eigenvalue of C " << r.born_min_eigenvalue / 1e9 << " GPa\n";
      if (!r.relaxed)
        std::cerr << "demcp: warning: the probe's relaxation did not converge (unbalanced-force ratio "
                  << r.relax_residual << ", elastic.relax_tolerance " << c.get_real("elastic.relax_tolerance")
                  << ", " << r.relax_iterations << " iterations)"
                  << (r.negative_curvature ? ": it met an unstable mode, so the cell is not stable and C is not its "
                                             "relaxed stiffness (check with --check-stability)"
                                           : ": raise elastic.max_iterations")
                  << "\n";
      if (r.nonlinearity > kProbeNonlinearity)
        std::cerr << "demcp: warning: the probe's response is not linear: at elastic.strain "
                  << c.get_real("elastic.strain") << " its second-order part is " << r.nonlinearity
                  << " of the first-order part, so C is a secant over the strain, not the elastic stiffness (lower "
                     "elastic.strain)\n";
      if (const auto t = elastic_target.target())
        std::cout << "target C11 " << t->C11 / 1e9 << ", C12 " << t->C12 / 1e9 << ", C44 " << t->C44 / 1e9 << " GPa\n";
      return 0;
    }
    if (*fit) {
      const auto t = fit_target.target();
      if (!t) throw InputError("fit: give --material ID or --C11, --C12 and --C44 (GPa)");
      require_valid_target(*t);  // before the output folder is made
      const fs::path out = command_output_dir(fit_args, "fit");
      check_result_file(out / "fit.json", {}, fit_force, "fit: output");
      const FitResult r = fit_model == "manybody" ? fit_manybody_model(*t, load(fit_args)) : fit_pair_model(*t, load(fit_args));
      write_result(out / "fit.json", fit_json(r), fit_force);
      std::cout << "achieved C11 " << r.achieved.C11 / 1e9 << ", C12 " << r.achieved.C12 / 1e9 << ", C44 "
                << r.achieved.C44 / 1e9 << " GPa; " << (r.reachable ? "reachable" : "NOT reachable: " + r.reason)
                << "; " << (out / "fit.json").string() << "\n";
      return 0;
    }
    if (*map) {
      const fs::path out = command_output_dir(map_args, "map");
      remove_stale_temp_files_of(out / "domain.csv");
      const DomainMap m = domain_map(load(map_args));
      write_domain_csv(m, out / "domain.csv");
      // An absolute folder, so that it is never taken for an option of the script.
      if (run_program({"/usr/bin/python3", std::string(DEMCP_SCRIPTS_DIR) + "/plot_domain.py", fs::absolute(out).string()},
                      false) != 0)
        std::cerr << "demcp: note: domain.png not written (needs /usr/bin/python3 with matplotlib)\n";
      std::cout << m.points.size() << " points; " << (out / "domain.csv").string() << "\n";
      return 0;
    }
    if (*fields) {
      const fs::path cur = fields_cur;
      const fs::path out = fields_out.empty() ? cur.parent_path() / (cur.stem().string() + "_fields.vtu") : fs::path(fields_out);
      check_result_file(out, {fields_ref, fields_cur}, fields_force, "fields: output");
      const FrameFieldsSummary r = write_fields_between_frames(fields_ref, fields_cur, out);
      const Mat3& F = r.F_macro;
      std::cout << r.elements << " elements, " << r.cage_bonds << " cage bonds (intact in REF), " << r.cage_bonds_broken
                << " of them broken in CUR, " << r.without_cage << " elements with < 3 cage neighbours\n"
                << "macroscopic F: [" << F(0, 0) << " " << F(0, 1) << " " << F(0, 2) << "; " << F(1, 0) << " " << F(1, 1)
                << " " << F(1, 2) << "; " << F(2, 0) << " " << F(2, 1) << " " << F(2, 2) << "]\n"
                << "d2min mean " << r.d2min_mean << " m^2, max " << r.d2min_max << " m^2; shear_strain mean "
                << r.shear_strain_mean << ", max " << r.shear_strain_max << "; " << out.string() << "\n";
      for (const auto& [name, l] : {std::pair{"shear_strain", r.shear_localisation},
                                    std::pair{"volumetric_strain", r.volumetric_localisation}}) {
        const Vec3 w = l.extents.sigma * 1e3;
        std::cout << fmt::format(
            "largest {:g} % of {}: {} elements in {} clusters over the cage bonds (mean size {:.3g}; as many at random: "
            "{:.3g}), the largest {} elements, principal extents {:.3g} {:.3g} {:.3g} mm (standard deviations; a "
            "band is thin along the first), its normal {:.0f} deg from z\n",
            100 * localisation_fraction, name, l.marked, l.clusters, l.mean_size(), l.control_mean_size(), l.largest,
            w[0], w[1], w[2], std::acos(std::min(1.0, std::abs(l.extents.axes(2, 0)))) * 180 / M_PI);
      }
      return 0;
    }
    if (*texture.app) return texture.execute();
    if (*bench) {
      const BenchResult r = run_bench(bench_opts);
      std::cout << (bench_json_out ? bench_json(r) : bench_text(r)) << "\n";
      return 0;
    }
  } catch (const InputError& e) {
    std::cerr << "demcp: error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::bad_input);
  } catch (const fs::filesystem_error& e) {
    // A folder or file the user named that cannot be made or read (not a folder, no space, read-only).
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
