// SPDX-License-Identifier: MIT
// demcp elastic (the stiffness of a periodic cell), demcp fit (bond laws to cubic constants) and
// demcp map (the domain of constants the bond laws reach): each a command and its printing.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/util/error.hpp"
#include "demcp/util/locations.hpp"

namespace demcp::cli {

namespace fs = std::filesystem;

namespace {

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

// The probe count of a fit is an upper bound: it stops once the target is met.
ProbeProgress probe_progress(Progress& p, const char* of) {
  return [&p, of](int probe, int probes) { p.update(fmt::format("probe {} of {}{}", probe, of, probes)); };
}

// ---- elastic ----

struct ElasticArgs {
  CommonArgs common;
  TargetArgs target;
  bool force = false;
  bool check_stability = false;
};

void print_elastic(const ElasticReport& r, const Config& c, const fs::path& file, const std::optional<CubicTarget>& t) {
  std::cout << "C11 " << r.headline.C11 / 1e9 << " GPa, C12 " << r.headline.C12 / 1e9 << " GPa, C44 "
            << r.headline.C44 / 1e9 << " GPa (" << (r.crystal_frame ? "crystal" : "sample") << " frame), Zener "
            << r.headline.zener << ", K " << r.iso.K / 1e9 << " GPa, G " << r.iso.G / 1e9 << " GPa; " << file.string()
            << "\n";
  if (r.stability)
    std::cout << (stable(r) ? "STABLE" : "UNSTABLE") << ": Hessian eigenvalues " << r.stability->lambda_min << " to "
              << r.stability->lambda_max << " 1/s^2 (" << r.stability->iterations
              << " Lanczos steps), smallest eigenvalue of C " << r.born_min_eigenvalue / 1e9 << " GPa\n";
  if (!r.relaxed)
    std::cerr << "demcp: warning: the probe's relaxation did not converge (unbalanced-force ratio " << r.relax_residual
              << ", elastic.relax_tolerance " << c.get_real("elastic.relax_tolerance") << ", " << r.relax_iterations
              << " iterations)"
              << (r.negative_curvature ? ": it met an unstable mode, so the cell is not stable and C is not its "
                                         "relaxed stiffness (check with --check-stability)"
                                       : ": raise elastic.max_iterations")
              << "\n";
  if (r.nonlinearity > kProbeNonlinearity)
    std::cerr << "demcp: warning: the probe's response is not linear: at elastic.strain "
              << c.get_real("elastic.strain") << " its second-order part is " << r.nonlinearity
              << " of the first-order part, so C is a secant over the strain, not the elastic stiffness (lower "
                 "elastic.strain)\n";
  if (t) std::cout << "target C11 " << t->C11 / 1e9 << ", C12 " << t->C12 / 1e9 << ", C44 " << t->C44 / 1e9 << " GPa\n";
}

int elastic(const ElasticArgs& e) {
  const CommonArgs& a = e.common;
  const Config c = load(a);
  const fs::path file = config_result_file(a, "elastic", "stiffness.json", e.force);
  use_threads(a);
  const ElasticReport r = [&] {
    Progress progress("elastic", a.quiet);
    return elastic_report(c, e.check_stability, [&](const std::string& phase) { progress.update(phase); });
  }();
  write_result(file, stiffness_json(r), e.force);
  print_elastic(r, c, file, e.target.target());
  return 0;
}

// ---- fit ----

struct FitArgs {
  CommonArgs common;
  TargetArgs target;
  std::string model = "pair";
  bool force = false;
};

void print_fit(const FitResult& r, const fs::path& file) {
  std::cout << "achieved C11 " << r.achieved.C11 / 1e9 << ", C12 " << r.achieved.C12 / 1e9 << ", C44 "
            << r.achieved.C44 / 1e9 << " GPa; " << (r.reachable ? "reachable" : "NOT reachable: " + r.reason) << "; "
            << file.string() << "\n";
}

int fit(const FitArgs& f) {
  const CommonArgs& a = f.common;
  const auto t = f.target.target();
  if (!t) throw InputError("fit: give --material ID or --C11, --C12 and --C44 (GPa)");
  require_valid_target(*t);  // before the output folder is made
  const Config base = load(a);
  const fs::path file = config_result_file(a, "fit", "fit.json", f.force);
  use_threads(a);
  const FitResult r = [&] {
    Progress progress("fit", a.quiet);
    FitOptions options = f.model == "manybody" ? kManyBodyFitOptions : FitOptions{};
    options.on_probe = probe_progress(progress, "at most ");
    progress.update("assembling the cell");
    return f.model == "manybody" ? fit_manybody_model(*t, base, options) : fit_pair_model(*t, base, options);
  }();
  write_result(file, fit_json(r), f.force);
  print_fit(r, file);
  return 0;
}

// ---- map ----

int map(const CommonArgs& a) {
  const Config base = load(a);
  const fs::path out = command_output_dir(a, "map");
  remove_stale_temp_files_of(out / "domain.csv");
  use_threads(a);
  const DomainMap m = [&] {
    Progress progress("map", a.quiet);
    DomainOptions options;
    options.on_probe = probe_progress(progress, "");
    progress.update("assembling the cell, affine sweep");
    return domain_map(base, options);
  }();
  write_domain_csv(m, out / "domain.csv");
  // An absolute folder, so that it is never taken for an option of the script.
  if (const std::string why = run_plot_script("plot_domain.py", {fs::absolute(out).string()}, false); !why.empty())
    std::cerr << "demcp: note: domain.png not written: " << why << "\n";
  std::cout << m.points.size() << " points; " << (out / "domain.csv").string() << "\n";
  return 0;
}

}  // namespace

Command add_elastic_command(CLI::App& app) {
  auto e = std::make_shared<ElasticArgs>();
  auto* cmd = app.add_subcommand("elastic", "Measure the 6x6 stiffness of the config's material on a periodic cell");
  add_common_options(cmd, e->common, kAll, "results/elastic/");
  add_target_options(cmd, e->target);
  cmd->add_flag("--force", e->force, "Replace an earlier stiffness.json in the output folder");
  cmd->add_flag("--check-stability", e->check_stability,
                "Also check stability: smallest eigenvalue of the mass-weighted Hessian and Born criterion");
  return {cmd, [e] { return elastic(*e); }};
}

Command add_fit_command(CLI::App& app) {
  auto f = std::make_shared<FitArgs>();
  auto* cmd = app.add_subcommand("fit", "Calibrate the bond stiffness distributions to cubic elastic constants");
  add_common_options(cmd, f->common, kAll, "results/fit/");
  cmd->add_option("--model", f->model, "pair: direction-dependent bonds only; manybody: plus the local-strain term")
      ->check(CLI::IsMember({"pair", "manybody"}));
  add_target_options(cmd, f->target);
  cmd->add_flag("--force", f->force, "Replace an earlier fit.json in the output folder");
  return {cmd, [f] { return fit(*f); }};
}

Command add_map_command(CLI::App& app) {
  auto a = std::make_shared<CommonArgs>();
  auto* cmd = app.add_subcommand("map", "The (C12/C11, C44/C11) domain each stiffness distribution reaches");
  add_common_options(cmd, *a, kAll, "results/map/");
  return {cmd, [a] { return map(*a); }};
}

}  // namespace demcp::cli
