// SPDX-License-Identifier: MIT
// Property: a run of any valid configuration ends as the README's exit codes promise. Configurations
// are drawn from the parameter table itself (so a new key is covered when it is added): each key, with
// some probability, gets a random value inside its documented range. Specimens are kept small and runs
// short. Every run must end in 0, 2 or 3, never 1 (an internal error) nor a crash or hang; a run that
// ends in 0 must leave a summary.json and a CSV that are complete, finite and consistent. Seeded:
// DEMCP_PROPERTY_SEED and DEMCP_PROPERTY_TRIALS explore further; a failure prints the command.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "../support/cli.hpp"
#include "demcp/config/config.hpp"
#include "demcp/config/schema.hpp"
#include "run_files.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int max_steps = 200;

// splitmix64: the same numbers with every standard library.
struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double between(double a, double b) { return a + (b - a) * uniform(); }
  bool chance(double p) { return uniform() < p; }
};

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The scale of an open range's values when the default is 0 ("automatic"), by unit.
double unit_scale(const std::string& unit) {
  if (unit == "Pa") return 1e9;
  if (unit == "m") return 1e-3;
  if (unit == "s") return 1e-7;
  if (unit == "1/s") return 1e6;
  if (unit == "kg/m^3") return 1e4;
  if (unit == "deg") return 10;
  return 1;
}

// One value inside spec's range: uniform on a closed range, else the default's scale (or the unit's)
// times 10^U(-3, 3) from the bound, on either side where both are open; 0 (automatic) a third of the
// time when it is the default.
double draw(Rng& rng, const demcp::ParamSpec& spec, double fallback_default) {
  const bool integer = spec.type == demcp::ParamType::integer;
  for (int attempt = 0; attempt < 100; ++attempt) {
    double v;
    if (std::isfinite(spec.min) && std::isfinite(spec.max)) {
      v = rng.between(spec.min, spec.max);
    } else {
      if (fallback_default == 0 && rng.chance(1.0 / 3)) return 0;
      const double scale = fallback_default != 0 ? std::abs(fallback_default) : unit_scale(spec.unit);
      const double magnitude = scale * std::pow(10.0, rng.between(-3, 3));
      if (std::isfinite(spec.min)) v = spec.min + magnitude;
      else if (std::isfinite(spec.max)) v = spec.max - magnitude;
      else v = rng.chance(0.5) ? magnitude : -magnitude;
    }
    if (integer) v = std::round(v);
    if (demcp::in_range(spec, v)) return v;
  }
  return fallback_default;
}

// Keys whose range sets the specimen's size (element and grain counts) are drawn from a small part
// of it: huge specimens are another test's concern (input limits), not what this property is about.
// The plot (a Python process per run) and the file keys are left at their defaults.
bool small_specimen_value(Rng& rng, const std::string& key, std::string& value) {
  const double d = 2.5e-3;
  if (key == "packing.radius_min") value = number(rng.between(1.3e-4, 2.2e-4));
  else if (key == "packing.radius_max") value = number(rng.between(2.2e-4, 3e-4));
  else if (key == "specimen.gauge_diameter") value = number(rng.between(2e-3, 3e-3));
  else if (key == "specimen.gauge_length") value = number(rng.chance(0.3) ? 0 : rng.between(0.5 * d, 2.5 * d));
  else if (key == "specimen.fillet_radius" || key == "specimen.grip_length")
    value = number(rng.chance(0.3) ? 0 : rng.between(0.2 * d, 1.5 * d));
  else if (key == "specimen.grip_diameter") value = number(rng.chance(0.3) ? 0 : rng.between(0.8 * d, 2 * d));
  else if (key == "specimen.size")
    value = "[" + number(rng.between(1.5e-3, 3e-3)) + ", " + number(rng.between(1.5e-3, 3e-3)) + ", " +
            number(rng.between(3e-3, 6e-3)) + "]";
  else if (key == "packing.lattice_cells")
    value = "[" + number(std::round(rng.between(1, 6))) + ", " + number(std::round(rng.between(1, 6))) + ", " +
            number(std::round(rng.between(2, 12))) + "]";
  else if (key == "grains.count") value = number(std::round(rng.between(1, 40)));
  else if (key == "grains.mean_size") value = number(rng.chance(0.5) ? 0 : rng.between(5e-4, 5e-3));
  else if (key == "elastic.cell_elements") value = number(std::round(rng.between(8, 1500)));
  else return false;
  return true;
}

struct Draw {
  std::vector<std::string> sets;  // KEY=VALUE
};

Draw draw_config(Rng& rng, double p) {
  Draw d;
  // Every draw starts from a small specimen.
  d.sets = {"specimen.shape=cylinder", "specimen.gauge_diameter=2.5e-3", "specimen.gauge_length=5e-3",
            "output.plot=false", "output.record_every=20", "output.vtk_every=100"};
  for (const demcp::ParamSpec& spec : demcp::parameter_table()) {
    if (spec.key == "output.plot" || spec.type == demcp::ParamType::string) continue;
    if (!rng.chance(p)) continue;
    std::string value;
    if (small_specimen_value(rng, spec.key, value)) {
    } else if (spec.type == demcp::ParamType::boolean) {
      value = rng.chance(0.5) ? "true" : "false";
    } else if (spec.type == demcp::ParamType::choice) {
      value = spec.choices[static_cast<std::size_t>(rng.uniform() * static_cast<double>(spec.choices.size()))];
    } else if (spec.type == demcp::ParamType::real_list) {
      std::stringstream defaults(spec.default_value.substr(1, spec.default_value.size() - 2));
      std::string item;
      value = "[";
      for (int k = 0; std::getline(defaults, item, ','); ++k)
        value += (k ? ", " : "") + number(draw(rng, spec, std::stod(item)));
      value += "]";
    } else {
      value = number(draw(rng, spec, std::stod(spec.default_value)));
    }
    d.sets.push_back(spec.key + "=" + value);
  }
  return d;
}

// Why an exit-0 run's outputs are not complete, finite and consistent; empty if they are.
std::string check_outputs(const fs::path& out) {
  std::ostringstream why;
  if (!fs::exists(out / "summary.json")) return "no summary.json";
  const nlohmann::json j = demcp::test::json_file(out / "summary.json");
  static const std::set<std::string> may_be_null = {"youngs_modulus_Pa", "yield_stress_0p2_Pa", "strain_at_fracture",
                                                    "quasi_static_first_exceeded_step", "escape_first_step",
                                                    "separation_step"};
  for (const auto& [key, value] : j.items()) {
    if (value.is_null() && !may_be_null.count(key)) why << key << " is null; ";
    if (value.is_number_float() && !std::isfinite(value.get<double>())) why << key << " is not finite; ";
  }
  const std::string reason = j.value("stop_reason", "");
  if (reason != "fractured" && reason != "strain_limit" && reason != "step_limit") why << "stop_reason '" << reason << "'; ";
  const auto steps = j.value("steps", 0);
  if (steps < 1 || steps > max_steps) why << "steps " << steps << "; ";
  if (reason == "step_limit" && steps != max_steps) why << "step_limit after " << steps << " steps; ";
  if (j.value("fractured", false) != (reason == "fractured")) why << "fractured against stop_reason " << reason << "; ";
  if (reason == "fractured" && j["strain_at_fracture"].is_null()) why << "fractured without strain_at_fracture; ";
  const auto n = j.value("n_elements", 0ul);
  for (const char* key : {"elements_escaped", "free_elements", "largest_piece_elements"})
    if (j.value(key, 0ul) > n) why << key << " above n_elements; ";

  // The CSV: one row per record and a last one at the end, all finite, agreeing with the summary.
  const demcp::Config config = demcp::load_config((out / "config.yaml").string(), {});
  const auto every = static_cast<int>(config.get_int("output.record_every"));
  const auto rows = demcp::test::csv_rows(demcp::test::file_text(out / "stress_strain.csv"));
  const std::size_t expected = static_cast<std::size_t>(steps / every + 1 + (steps % every != 0));
  if (rows.size() != expected) why << rows.size() << " CSV rows, not " << expected << "; ";
  std::vector<double> last;
  for (const auto& row : rows) {
    last.clear();
    std::stringstream cells(row);
    std::string cell;
    while (std::getline(cells, cell, ',')) last.push_back(std::strtod(cell.c_str(), nullptr));
    for (double v : last)
      if (!std::isfinite(v)) why << "CSV row '" << row.substr(0, 40) << "...' is not finite; ";
  }
  if (last.size() >= 8) {
    if (last[0] != steps) why << "last CSV row at step " << last[0] << "; ";
    if (last[2] != j.value("final_strain", std::nan(""))) why << "final_strain is not the last row's; ";
    if (last[6] != j.value("bonds_broken_tension", 0.0) + j.value("bonds_broken_shear", 0.0))
      why << "bonds broken in the CSV and the summary differ; ";
    if (last[7] != j.value("bonds_reformed", 0.0)) why << "bonds reformed in the CSV and the summary differ; ";
    if (last[5] > j.value("n_bonds", 0.0)) why << "more intact bonds than bonds; ";
    if (reason == "strain_limit" && std::max(last[2], last[3]) < config.get_real("loading.max_strain"))
      why << "strain_limit below loading.max_strain; ";
  } else {
    why << "no complete last CSV row; ";
  }
  return why.str();
}

}  // namespace

TEST(Property, RandomValidConfigsEndAsTheExitCodesPromise) {
  const char* seed_env = std::getenv("DEMCP_PROPERTY_SEED");
  const char* trials_env = std::getenv("DEMCP_PROPERTY_TRIALS");
  Rng rng{seed_env ? std::strtoull(seed_env, nullptr, 10) : 20261218ull};
  const int trials = trials_env ? std::atoi(trials_env) : 60;
  const fs::path dir = demcp::test::scratch_dir("property");
  int by_code[4] = {0, 0, 0, 0};
  for (int t = 0; t < trials; ++t) {
    // From a few keys changed to a third of them.
    const Draw d = draw_config(rng, t % 3 == 0 ? 0.03 : t % 3 == 1 ? 0.1 : 0.3);
    const fs::path out = dir / ("run" + std::to_string(t));
    std::string args = "run --quiet --threads 1 --max-steps " + std::to_string(max_steps) + " --out " + out.string();
    for (const auto& s : d.sets) args += " --set '" + s + "'";
    const auto r = demcp::test::run_demcp_within(60, args);
    const std::string tail = r.output.substr(r.output.size() > 600 ? r.output.size() - 600 : 0);
    EXPECT_TRUE(r.code == 0 || r.code == 2 || r.code == 3) << "exit " << r.code << ": demcp " << args << "\n" << tail;
    if (r.code < 0 || r.code > 3) continue;
    ++by_code[r.code];
    if (r.code == 0) {
      const std::string why = check_outputs(out);
      EXPECT_EQ(why, "") << "demcp " << args;
    } else if (r.code == 2) {
      EXPECT_NE(r.output.find("demcp: error: "), std::string::npos) << "demcp " << args << "\n" << tail;
    } else {
      const auto at = r.output.find("numerical failure at step ");
      EXPECT_NE(at, std::string::npos) << "demcp " << args << "\n" << tail;
      // Which bound stopped it, to judge that it was a blow-up.
      if (at != std::string::npos)
        std::printf("run %d: %s\n  demcp %s\n", t, r.output.substr(at, r.output.find('\n', at) - at).c_str(), args.c_str());
    }
    fs::remove_all(out);
  }
  std::printf("exit 0: %d, exit 2: %d, exit 3: %d of %d runs\n", by_code[0], by_code[2], by_code[3], trials);
  // Not vacuous: a good share of the draws run and are checked.
  EXPECT_GE(by_code[0], trials / 4);
}
