// SPDX-License-Identifier: MIT
#include "demcp/simulation/calibration.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <variant>

#include <fmt/format.h>

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/crystal/affine_stiffness.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/io/json_summary.hpp"
#include "demcp/manybody/voigt.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/resources.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

// ---- Elastic constants of an assembly ---------------------------------------------------------

Config probe_config(const Config& config) {
  Config c = config;
  const Origin origin{"elastic probe", 0, 0};
  if (c.get_string("specimen.shape") != "periodic") c.set("specimen.shape", "periodic", origin);
  // The probe shears the periodic cell, and the contact search works on orthorhombic cells only (it
  // threw inside the probe's parallel loop, which ended the process).
  c.require(!c.get_bool("contact.enabled"), "contact.enabled",
            "the elastic probe shears the periodic cell and the contact search needs an orthorhombic one; allowed: "
            "false for demcp elastic, fit and map");
  if (!c.is_set_by_user("specimen.size") && c.get_string("packing.type") == "random") {
    // Cell edge L with N elements: N <r^3> 4/3 pi = (1 - porosity) L^3, radii uniform in [r0, r1].
    const double r0 = c.get_real("packing.radius_min"), r1 = c.get_real("packing.radius_max");
    const double mean_r3 = r1 > r0 ? (std::pow(r1, 4) - std::pow(r0, 4)) / (4.0 * (r1 - r0)) : r0 * r0 * r0;
    const double solid = 1.0 - c.get_real("packing.porosity");
    const auto elements = static_cast<double>(c.get_int("elastic.cell_elements"));
    const double edge = std::cbrt(elements * 4.0 / 3.0 * M_PI * mean_r3 / solid);
    const double min_edge = min_periodic_edge(c);
    c.require(edge >= min_edge, "elastic.cell_elements",
              fmt::format("{} elements make a cell of edge {:g} m, narrower than the pair search needs ({:g} m, three "
                          "bonding cutoffs at packing.radius_max {:g} m); allowed: at least {:.0f} elements",
                          elements, edge, min_edge, r1, std::ceil(elements * std::pow(min_edge / edge, 3))));
    c.set("specimen.size", fmt::format("[{0:.17g}, {0:.17g}, {0:.17g}]", edge), origin);
    require_memory(estimate_memory(c, geometry_from_config(c)), available_memory_bytes(), "key 'elastic.cell_elements'");
  }
  return c;
}

ProbeSettings probe_settings(const Config& config) {
  ProbeSettings p;
  p.strain = config.get_real("elastic.strain");
  p.relax_tolerance = config.get_real("elastic.relax_tolerance");
  p.max_iterations = static_cast<int>(config.get_int("elastic.max_iterations"));
  return p;
}

double affine_nonlinearity(const System& reference, double h) {
  System rest = reference;
  rest.model.bond.rules.break_in_tension = rest.model.bond.rules.break_in_shear = false;
  rest.model.bond.rewiring = false;
  const auto stress = [&](int J, double strain) {
    System s = rest;
    const Mat3 F = Mat3::Identity() + voigt_strain(J, strain);
    for (Vec3& p : s.elements.x) p = F * p;
    s.cell.H = F * s.cell.H;
    evaluate_forces(s, false);
    const Mat3 sigma = love_weber_stress(s);
    return Vec6((Vec6() << sigma(0, 0), sigma(1, 1), sigma(2, 2), sigma(1, 2), sigma(0, 2), sigma(0, 1)).finished());
  };
  const Vec6 at_rest = stress(0, 0.0);
  double even = 0, odd = 0;
  for (int J = 0; J < 6; ++J) {
    const Vec6 plus = stress(J, h), minus = stress(J, -h);
    even = std::max(even, (plus + minus - 2 * at_rest).cwiseAbs().maxCoeff());
    odd = std::max(odd, (plus - minus).cwiseAbs().maxCoeff());
  }
  return odd > 0 ? even / odd : 0.0;
}

bool has_crystal_frame(const Model& model) {
  const auto anisotropic = [](const DirectionLaw& law) { return !std::holds_alternative<IsotropicDirection>(law); };
  const ManyBodyModel& term = model.manybody;
  const bool cubic_term =
      term.type == ManyBodyType::local_strain && (term.dC11 != 0 || term.dC12 != 0 || term.dC44 != 0);
  return model.grain_g.size() == 1 && (anisotropic(model.normal_law) || anisotropic(model.shear_law) || cubic_term);
}

ElasticReport measure_elastic(const System& reference, const ProbeSettings& settings) {
  if (!reference.cell.periodic)
    throw InputError("key 'specimen.shape': the elastic probe needs a periodic cell (specimen.shape: periodic)");
  const StiffnessMeasurement m = measure_stiffness(reference, settings);
  const Mat3 g = reference.model.grain_g.empty() ? Mat3::Identity() : reference.model.grain_g.front();
  ElasticReport r;
  r.C_sample = m.C;
  r.C_unrelaxed = m.C_unrelaxed;
  // g maps sample-frame vectors to crystal-frame ones, so the crystal-frame tensor is C rotated by g.
  r.crystal = fit_cubic(rotate_voigt_stiffness(m.C, g));
  r.crystal_frame = has_crystal_frame(reference.model);
  r.headline = r.crystal_frame ? r.crystal : fit_cubic(m.C);
  r.iso = isotropic_projection(m.C);
  r.asymmetry = m.asymmetry;
  r.relax_iterations = m.max_iterations_used;
  r.relax_residual = m.worst_residual;
  r.relaxed = !m.negative_curvature && m.max_iterations_used < settings.max_iterations;
  r.negative_curvature = m.negative_curvature;
  r.born_min_eigenvalue =
      Eigen::SelfAdjointEigenSolver<Mat6>(mandel_form(m.C), Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  r.elements = reference.elements.size();
  r.bonds = reference.bonds.size();
  r.nonlinearity = affine_nonlinearity(reference, settings.strain);
  return r;
}

ElasticReport elastic_report(const Config& config, bool with_stability) {
  const Config c = probe_config(config);
  const Assembly a = build_assembly(c);
  ElasticReport r = measure_elastic(a.system, probe_settings(c));
  if (with_stability) r.stability = check_stability(a.system);
  return r;
}

bool stable(const ElasticReport& r) {
  return r.born_min_eigenvalue > 0 && !r.negative_curvature && (!r.stability || r.stability->stable);
}

namespace {
nlohmann::json matrix_json(const Mat6& C) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(C(i, j));
    rows.push_back(row);
  }
  return rows;
}
nlohmann::json constants_json(const CubicTarget& c) {
  return {{"C11_Pa", c.C11}, {"C12_Pa", c.C12}, {"C44_Pa", c.C44}};
}
nlohmann::json stability_json(const std::optional<StabilityReport>& r) {
  if (!r) return nullptr;
  return {{"lambda_min_per_s2", r->lambda_min}, {"lambda_max_per_s2", r->lambda_max},
          {"residual_per_s2", r->residual_min}, {"lanczos_iterations", r->iterations},
          {"dofs", r->dofs},                    {"stable", r->stable}};
}
}  // namespace

std::string stiffness_json(const ElasticReport& r) {
  const nlohmann::json j = {
      {"C_voigt_Pa", matrix_json(r.C_sample)},
      {"C11_Pa", r.headline.C11},
      {"C12_Pa", r.headline.C12},
      {"C44_Pa", r.headline.C44},
      {"zener", json_number_or_null(r.headline.zener)},
      {"frame", r.crystal_frame ? "crystal" : "sample"},
      {"asymmetry", r.asymmetry},
      {"cubic_residual", r.headline.residual},
      {"K_Pa", r.iso.K},
      {"G_Pa", r.iso.G},
      {"C_unrelaxed_voigt_Pa", matrix_json(r.C_unrelaxed)},
      {"relax_iterations", r.relax_iterations},
      {"relax_residual", r.relax_residual},
      {"relaxed", r.relaxed},
      {"negative_curvature", r.negative_curvature},
      {"born_min_eigenvalue_Pa", r.born_min_eigenvalue},
      {"probe_nonlinearity", r.nonlinearity},
      {"stability", stability_json(r.stability)},
      {"stable", stable(r)},
      {"elements", r.elements},
      {"bonds", r.bonds},
  };
  return json_text(j);
}

Mat6 bond_network_affine_stiffness(const System& s) {
  std::vector<Vec3> n;
  std::vector<double> kn, ks, w;
  const double volume = s.cell.volume();
  for (std::uint32_t b = 0; b < s.bonds.size(); ++b) {
    if (s.bonds.state[b] != BondState::intact) continue;
    const Vec3 l = bond_branch(s, b);
    const double area = bond_section(bond_radius(s, b)).area;
    n.push_back(l.normalized());
    kn.push_back(s.bonds.kn[b] * area);
    ks.push_back(s.bonds.ks[b] * area);
    w.push_back(l.squaredNorm() / volume);
  }
  return affine_stiffness(n, kn, ks, w);
}

// ---- Reference materials ----------------------------------------------------------------------

namespace {
constexpr const char* kMaterialFile = "cubic_elastic_constants.csv";

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

std::filesystem::path data_directory() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("DEMCP_DATA_DIR"); env != nullptr && *env != '\0') candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / ".." / ".." / "data");
    candidates.push_back(exe.parent_path() / ".." / "share" / "demcp");
  }
  std::string tried;
  for (const fs::path& dir : candidates) {
    if (fs::is_regular_file(dir / kMaterialFile, ec)) return fs::weakly_canonical(dir, ec);
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw InputError(fmt::format("{} not found; set DEMCP_DATA_DIR to the folder holding it (tried: {})",
                               kMaterialFile, tried.empty() ? "nothing" : tried));
}

std::vector<MaterialEntry> material_table() {
  const std::filesystem::path path = data_directory() / kMaterialFile;
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path.string()));
  std::vector<MaterialEntry> table;
  std::vector<std::string> header;
  std::string line;
  int line_no = 0;
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(fmt::format("{}: header has no column '{}'", path.string(), name));
    return static_cast<std::size_t>(it - header.begin());
  };
  std::size_t id = 0, name = 0, structure = 0, c11 = 0, c12 = 0, c44 = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string> fields = split_csv_line(line);
    if (header.empty()) {
      header = fields;
      id = column("id"), name = column("name"), structure = column("structure"), c11 = column("C11_GPa"), c12 = column("C12_GPa"),
      c44 = column("C44_GPa");
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", path.string(), line_no, fields.size(),
                                   header.size()));
    auto gpa = [&](std::size_t k) {
      char* end = nullptr;
      const double v = std::strtod(fields[k].c_str(), &end);
      if (end == fields[k].c_str() || *end != '\0')
        throw InputError(fmt::format("{}:{}: column '{}' is not a number: '{}'", path.string(), line_no, header[k],
                                     fields[k]));
      return v * 1e9;
    };
    table.push_back({fields[id], fields[name], fields[structure], {gpa(c11), gpa(c12), gpa(c44)}});
  }
  return table;
}

bool is_metal(const MaterialEntry& m) {
  return m.structure == "fcc" || m.structure == "bcc" || m.structure == "B2" || m.structure == "γ/γ′";
}

CubicTarget material_constants(const std::string& id) {
  const std::vector<MaterialEntry> table = material_table();
  std::string ids;
  for (const MaterialEntry& m : table) {
    if (m.id == id) return m.constants;
    ids += (ids.empty() ? "" : ", ") + m.id;
  }
  throw InputError(fmt::format("--material '{}': unknown material; allowed: {}", id, ids));
}

// ---- Fitting the pair model -------------------------------------------------------------------

namespace {
const char* axes_name(AxisSet a) { return a == AxisSet::u111 ? "111" : "100"; }
const char* profile_name(SpheroidProfile p) { return p == SpheroidProfile::centred ? "centred" : "lobe"; }
const char* combine_name(Combiner c) { return c == Combiner::sum ? "sum" : "max"; }
}  // namespace

PairModel pair_family(AxisSet normal_axes, double aspect, double modulus, double stiffness_ratio) {
  const AxisSet shear_axes = normal_axes == AxisSet::u100 ? AxisSet::u111 : AxisSet::u100;
  return {{normal_axes, SpheroidProfile::lobe, Combiner::max, aspect, 1.0},
          {shear_axes, SpheroidProfile::lobe, Combiner::max, aspect, 1.0},
          modulus,
          stiffness_ratio};
}

std::vector<std::pair<std::string, std::string>> pair_model_settings(const PairModel& p) {
  std::vector<std::pair<std::string, std::string>> out{{"anisotropy.type", "spheroid"}};
  for (const auto& [prefix, d] : {std::pair{"anisotropy.normal", p.normal}, std::pair{"anisotropy.shear", p.shear}}) {
    const std::string key = prefix;
    out.emplace_back(key + ".axes", axes_name(d.axes));
    out.emplace_back(key + ".profile", profile_name(d.profile));
    out.emplace_back(key + ".combine", combine_name(d.combine));
    out.emplace_back(key + ".aspect", fmt::format("{:.17g}", d.a_i / d.a_j));
  }
  out.emplace_back("bonds.modulus", fmt::format("{:.17g}", p.modulus));
  out.emplace_back("bonds.stiffness_ratio", fmt::format("{:.17g}", p.stiffness_ratio));
  return out;
}

Config with_pair_model(const Config& config, const PairModel& p) {
  Config c = config;
  const Origin origin{"demcp fit", 0, 0};
  for (const auto& [key, value] : pair_model_settings(p)) c.set(key, value, origin);
  return c;
}

System apply_pair_model(const System& reference, const PairModel& p, double safety) {
  System s = reference;
  s.model.normal_law = make_spheroid_law(p.normal);
  s.model.shear_law = make_spheroid_law(p.shear);
  s.model.bond.modulus = p.modulus;
  s.model.bond.stiffness_ratio = p.stiffness_ratio;
  for (Vec3& v : s.elements.v) v.setZero();
  for (Vec3& w : s.elements.omega) w.setZero();
  for (std::uint32_t b = 0; b < s.bonds.size(); ++b) reset_bond(s, b);
  s.dt = safety * critical_timestep(s);
  return s;
}

BondFabric crystal_bond_fabric(const System& s) {
  BondFabric f;
  const Mat3 g = s.model.grain_g.empty() ? Mat3::Identity() : s.model.grain_g.front();
  const double volume = s.cell.volume();
  for (std::uint32_t b = 0; b < s.bonds.size(); ++b) {
    if (s.bonds.state[b] != BondState::intact) continue;
    const Vec3 l = bond_branch(s, b);
    f.n.push_back(g * l.normalized());
    f.geometry.push_back(bond_section(bond_radius(s, b)).area /
                         (s.elements.radius[s.bonds.i[b]] + s.elements.radius[s.bonds.j[b]]));
    f.weight.push_back(l.squaredNorm() / volume);
  }
  return f;
}

Mat6 affine_pair_stiffness(const BondFabric& fabric, const PairModel& p) {
  const DirectionLaw normal = make_spheroid_law(p.normal), shear = make_spheroid_law(p.shear);
  std::vector<double> kn(fabric.n.size()), ks(fabric.n.size());
  for (std::size_t b = 0; b < fabric.n.size(); ++b) {
    const double k0 = p.modulus * fabric.geometry[b];
    kn[b] = k0 * direction_factor(normal, fabric.n[b]);
    ks[b] = k0 / p.stiffness_ratio * direction_factor(shear, fabric.n[b]);
  }
  return affine_stiffness(fabric.n, kn, ks, fabric.weight);
}

namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

CubicTarget cubic_constants(const Mat6& C) {
  const CubicFit f = fit_cubic(C);
  return {f.C11, f.C12, f.C44};
}

std::array<double, 3> as_array(const CubicTarget& c) { return {c.C11, c.C12, c.C44}; }

// Affine C of the family at unit modulus, split as C = normal + shear / stiffness_ratio (eq. 1.1 is
// linear in k_n and k_s), crystal frame.
struct AffineParts {
  Mat6 normal, shear;
  Mat6 at(double modulus, double stiffness_ratio) const { return modulus * (normal + shear / stiffness_ratio); }
};

AffineParts affine_parts(const BondFabric& fabric, AxisSet axes, double aspect) {
  const PairModel p = pair_family(axes, aspect, 1.0, 1.0);
  const DirectionLaw normal = make_spheroid_law(p.normal), shear = make_spheroid_law(p.shear);
  const std::size_t n = fabric.n.size();
  std::vector<double> kn(n), ks(n), zero(n, 0.0);
  for (std::size_t b = 0; b < n; ++b) {
    kn[b] = fabric.geometry[b] * direction_factor(normal, fabric.n[b]);
    ks[b] = fabric.geometry[b] * direction_factor(shear, fabric.n[b]);
  }
  return {affine_stiffness(fabric.n, kn, zero, fabric.weight), affine_stiffness(fabric.n, zero, ks, fabric.weight)};
}

// The modulus factor s minimising the squared relative errors s m_k / t_k - 1 (C is proportional to
// the bond modulus), and those errors.
struct ScaledMatch {
  double scale;
  std::array<double, 3> error;
  double rms;
};

ScaledMatch scaled_match(const CubicTarget& model, const CubicTarget& target) {
  const std::array<double, 3> m = as_array(model), t = as_array(target);
  double sa = 0, saa = 0;
  std::array<double, 3> a{};
  for (int k = 0; k < 3; ++k) {
    a[k] = m[k] / t[k];
    sa += a[k];
    saa += a[k] * a[k];
  }
  ScaledMatch out{saa > 0 ? sa / saa : 0.0, {}, 0.0};
  if (!(out.scale > 0)) return {0.0, {-1, -1, -1}, std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 3; ++k) {
    out.error[k] = out.scale * a[k] - 1.0;
    out.rms += out.error[k] * out.error[k] / 3.0;
  }
  out.rms = std::sqrt(out.rms);
  return out;
}

// Search box of the fit, in x = (ln aspect, ln stiffness_ratio). k_n/k_s = 100 is close to the
// central-force limit (relaxed C44 within 12 % of it on a random packing) and relaxes 3x faster.
constexpr double kAspectMin = 0.25, kAspectMax = 8.0, kRatioMin = 0.5, kRatioMax = 100.0;

// Relaxation correction (measured - affine) / modulus of each constant as a linear function of x,
// fitted to the probes so far with a small ridge on the slope: one probe gives a constant, two a
// secant along their line, three or more a plane (a Broyden-like update of the affine model).
struct Correction {
  std::array<double, 3> value{};
  std::array<Vec2, 3> slope{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};  // Eigen types are not zeroed by {}
  Vec2 centre = Vec2::Zero();
  std::array<double, 3> at(const Vec2& x) const {
    std::array<double, 3> out{};
    for (int k = 0; k < 3; ++k) out[k] = value[k] + slope[k].dot(x - centre);
    return out;
  }
};

Correction fit_correction(const std::vector<Vec2>& x, const std::vector<std::array<double, 3>>& y) {
  Correction c;
  for (const Vec2& xi : x) c.centre += xi / static_cast<double>(x.size());
  Mat2 A = 1e-6 * Mat2::Identity();
  for (const Vec2& xi : x) A += (xi - c.centre) * (xi - c.centre).transpose();
  for (int k = 0; k < 3; ++k) {
    Vec2 rhs = Vec2::Zero();
    double mean = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      mean += y[i][k] / static_cast<double>(x.size());
      rhs += (x[i] - c.centre) * y[i][k];
    }
    c.value[k] = mean;
    c.slope[k] = A.ldlt().solve(rhs);
  }
  return c;
}

Vec2 clamp_to_box(const Vec2& x) {
  return {std::clamp(x[0], std::log(kAspectMin), std::log(kAspectMax)),
          std::clamp(x[1], std::log(kRatioMin), std::log(kRatioMax))};
}

// Nelder-Mead in 2D on a function already clamped to the box.
template <class F>
Vec2 nelder_mead(const F& f, Vec2 start, double step, int iterations) {
  std::array<Vec2, 3> p{start, start + Vec2(step, 0), start + Vec2(0, step)};
  std::array<double, 3> v{f(p[0]), f(p[1]), f(p[2])};
  for (int it = 0; it < iterations; ++it) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return v[a] < v[b]; });
    const int best = o[0], mid = o[1], worst = o[2];
    const Vec2 centroid = 0.5 * (p[best] + p[mid]);
    const Vec2 reflected = centroid + (centroid - p[worst]);
    const double fr = f(reflected);
    if (fr < v[best]) {
      const Vec2 expanded = centroid + 2.0 * (centroid - p[worst]);
      const double fe = f(expanded);
      if (fe < fr) {
        p[worst] = expanded, v[worst] = fe;
      } else {
        p[worst] = reflected, v[worst] = fr;
      }
    } else if (fr < v[mid]) {
      p[worst] = reflected, v[worst] = fr;
    } else {
      const Vec2 contracted = centroid + 0.5 * (p[worst] - centroid);
      const double fc = f(contracted);
      if (fc < v[worst]) {
        p[worst] = contracted, v[worst] = fc;
      } else {
        for (int k : {mid, worst}) {
          p[k] = 0.5 * (p[k] + p[best]);
          v[k] = f(p[k]);
        }
      }
    }
  }
  return clamp_to_box(p[static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin())]);
}

// The x minimising the RMS relative error of (affine + correction) against the target: a grid over
// the box, then Nelder-Mead from its best point.
Vec2 solve_surrogate(const BondFabric& fabric, AxisSet axes, const CubicTarget& target, const Correction& corr) {
  const auto rms_at = [&](const AffineParts& parts, const Vec2& x) {
    const CubicTarget a = cubic_constants(parts.at(1.0, std::exp(x[1])));
    const std::array<double, 3> d = corr.at(x);
    return scaled_match({a.C11 + d[0], a.C12 + d[1], a.C44 + d[2]}, target).rms;
  };
  constexpr int n_aspect = 17, n_ratio = 31;
  Vec2 best(0, 0);
  double best_rms = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_aspect; ++i) {
    const double la = std::log(kAspectMin) + i * std::log(kAspectMax / kAspectMin) / (n_aspect - 1);
    const AffineParts parts = affine_parts(fabric, axes, std::exp(la));
    for (int j = 0; j < n_ratio; ++j) {
      const Vec2 x(la, std::log(kRatioMin) + j * std::log(kRatioMax / kRatioMin) / (n_ratio - 1));
      const double r = rms_at(parts, x);
      if (r < best_rms) best_rms = r, best = x;
    }
  }
  const auto f = [&](const Vec2& x) {
    const Vec2 xc = clamp_to_box(x);
    return rms_at(affine_parts(fabric, axes, std::exp(xc[0])), xc) + (x - xc).squaredNorm();
  };
  return nelder_mead(f, best, 0.1, 60);
}

std::string percent_list(const std::array<double, 3>& e) {
  return fmt::format("C11 {:+.1f} %, C12 {:+.1f} %, C44 {:+.1f} %", 100 * e[0], 100 * e[1], 100 * e[2]);
}

std::string unreachable_reason(const CubicTarget& t, const CubicTarget& a, const std::array<double, 3>& error,
                               double tolerance) {
  std::vector<std::string> why;
  const double zener_t = 2 * t.C44 / (t.C11 - t.C12), zener_a = 2 * a.C44 / (a.C11 - a.C12);
  const double cauchy_t = t.C12 / t.C44, cauchy_a = a.C12 / a.C44;
  const bool cauchy_short = cauchy_t > 1.0 && cauchy_t > cauchy_a * (1.0 + tolerance);
  const bool zener_off = std::abs(zener_a / zener_t - 1.0) > tolerance;
  if (cauchy_short)
    why.push_back(fmt::format(
        "positive Cauchy pressure C12 - C44 = {:+.1f} GPa (C12/C44 = {:.2f}): pairwise bonds give C12 <= C44 in "
        "the affine limit (docs/derivations.md §1.4) and the relaxation of this random packing reaches only "
        "C12/C44 = {:.2f} at the nearest point; a many-body term is needed (--model manybody)",
        (t.C12 - t.C44) * 1e-9, cauchy_t, cauchy_a));
  if (zener_off)
    why.push_back(fmt::format("Zener ratio {:.2f} is outside what this pair model reaches on this packing (nearest "
                              "point: {:.2f})",
                              zener_t, zener_a));
  if (!cauchy_short && !zener_off)
    why.push_back(fmt::format("the combination C12/C44 = {:.2f} with Zener ratio {:.2f} is outside what this pair "
                              "model reaches on this packing (nearest point: {:.2f}, {:.2f})",
                              cauchy_t, zener_t, cauchy_a, zener_a));
  why.push_back(fmt::format("nearest reachable point misses by {} (tolerance {:.0f} %)", percent_list(error),
                            100 * tolerance));
  std::string out;
  for (const std::string& w : why) out += (out.empty() ? "" : "; ") + w;
  return out;
}

}  // namespace

Config fit_cell_config(const Config& base) {
  Config c = probe_config(base);
  const Origin origin{"demcp fit", 0, 0};
  if (c.get_int("grains.count") != 1) c.set("grains.count", "1", origin);
  if (c.get_real("grains.mean_size") > 0) c.set("grains.mean_size", "0", origin);
  if (c.get_string("grains.orientation") == "file") c.set("grains.orientation", "random", origin);
  return c;
}

void require_valid_target(const CubicTarget& t) {
  const std::string target =
      fmt::format("fit target C11 = {:g} GPa, C12 = {:g} GPa, C44 = {:g} GPa", t.C11 * 1e-9, t.C12 * 1e-9, t.C44 * 1e-9);
  if (!std::isfinite(t.C11) || !std::isfinite(t.C12) || !std::isfinite(t.C44))
    throw InputError(target + ": a constant is not a finite number");
  // Diamond, the stiffest crystal, has C11 = 1 080 GPa; a metal's constants are tens to hundreds of GPa.
  constexpr double lowest = 1e6, highest = 1e13;  // Pa
  const bool in_range = std::abs(t.C11) <= highest && std::abs(t.C12) <= highest && std::abs(t.C44) <= highest &&
                        std::abs(t.C11) >= lowest && std::abs(t.C44) >= lowest;
  // Born stability of a cubic crystal: its three eigen-moduli C11 - C12, C11 + 2 C12 and C44 positive.
  if (!(t.C11 - t.C12 > 0 && t.C11 + 2 * t.C12 > 0 && t.C44 > 0))
    throw InputError(fmt::format("{}: not a stable cubic crystal (Born: C11 - C12 > 0, C11 + 2 C12 > 0, C44 > 0; here "
                                 "C11 - C12 = {:g}, C11 + 2 C12 = {:g}, C44 = {:g} GPa)",
                                 target, (t.C11 - t.C12) * 1e-9, (t.C11 + 2 * t.C12) * 1e-9, t.C44 * 1e-9));
  if (!in_range)
    throw InputError(target + ": outside the constants of any crystal; allowed: |C11|, |C44| in [0.001, 10000] GPa "
                              "and |C12| <= 10000 GPa");
}

FitResult fit_pair_model(const CubicTarget& target, const Config& base, const FitOptions& options) {
  require_valid_target(target);
  const Config c = fit_cell_config(base);
  const double safety = c.get_real("dynamics.safety_factor");
  const ProbeSettings settings = probe_settings(c);
  const Assembly assembly = build_assembly(c);
  const BondFabric fabric = crystal_bond_fabric(assembly.system);
  // Prolate lobes along <111> give Z > 1, along <100> Z < 1 (docs/model.md §4).
  const double zener = 2 * target.C44 / (target.C11 - target.C12);
  const AxisSet axes = zener >= 1.0 ? AxisSet::u111 : AxisSet::u100;

  FitResult result;
  result.target = target;
  result.elements = assembly.system.elements.size();
  result.bonds = assembly.system.bonds.size();
  std::vector<Vec2> xs;
  std::vector<std::array<double, 3>> deltas;
  double best_rms = std::numeric_limits<double>::infinity();
  Correction corr;
  for (int probe = 0; probe <= options.probe_iterations; ++probe) {
    const Vec2 x = solve_surrogate(fabric, axes, target, corr);
    const AffineParts parts = affine_parts(fabric, axes, std::exp(x[0]));
    const CubicTarget unit_affine = cubic_constants(parts.at(1.0, std::exp(x[1])));
    const std::array<double, 3> d = corr.at(x);
    const ScaledMatch predicted =
        scaled_match({unit_affine.C11 + d[0], unit_affine.C12 + d[1], unit_affine.C44 + d[2]}, target);
    // Two probes fix the correction well enough: a predicted miss of twice the tolerance will not close.
    if (probe >= 2 && std::any_of(predicted.error.begin(), predicted.error.end(),
                                  [&](double e) { return std::abs(e) > 2.0 * options.tolerance; }))
      break;
    const double modulus = predicted.scale;
    const PairModel p = pair_family(axes, std::exp(x[0]), modulus, std::exp(x[1]));
    const ElasticReport r = measure_elastic(apply_pair_model(assembly.system, p, safety), settings);
    const CubicTarget measured{r.crystal.C11, r.crystal.C12, r.crystal.C44};
    const CubicTarget affine{modulus * unit_affine.C11, modulus * unit_affine.C12, modulus * unit_affine.C44};
    result.iterations.push_back({p, affine, measured});
    xs.push_back(x);
    deltas.push_back({(measured.C11 - affine.C11) / modulus, (measured.C12 - affine.C12) / modulus,
                      (measured.C44 - affine.C44) / modulus});
    corr = fit_correction(xs, deltas);
    // C is proportional to the modulus, so the measured point rescales exactly.
    const ScaledMatch m = scaled_match(measured, target);
    if (m.rms < best_rms) {
      best_rms = m.rms;
      result.parameters = p;
      result.parameters.modulus *= m.scale;
      result.achieved = {m.scale * measured.C11, m.scale * measured.C12, m.scale * measured.C44};
      result.rel_error = m.error;
    }
    if (std::all_of(m.error.begin(), m.error.end(), [&](double e) { return std::abs(e) <= options.converged; }))
      break;
  }
  result.settings = pair_model_settings(result.parameters);
  result.reachable = std::all_of(result.rel_error.begin(), result.rel_error.end(),
                                 [&](double e) { return std::abs(e) <= options.tolerance; });
  if (!result.reachable)
    result.reason = unreachable_reason(target, result.achieved, result.rel_error, options.tolerance);
  return result;
}

std::string fit_json(const FitResult& r) {
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [key, value] : r.settings) {
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    const bool numeric = end != value.c_str() && *end == '\0' && key.find(".axes") == std::string::npos;
    parameters[key] = numeric ? nlohmann::json(number) : nlohmann::json(value);
  }
  nlohmann::json iterations = nlohmann::json::array();
  for (const FitIteration& it : r.iterations) {
    nlohmann::json row = {{"modulus_Pa", it.parameters.modulus}, {"measured", constants_json(it.measured)}};
    if (r.model == "manybody") {
      row["delta"] = constants_json(it.delta);
    } else {
      row["aspect"] = it.parameters.normal.a_i / it.parameters.normal.a_j;
      row["stiffness_ratio"] = it.parameters.stiffness_ratio;
      row["affine"] = constants_json(it.affine);
    }
    iterations.push_back(row);
  }
  const nlohmann::json j = {
      {"model", r.model},
      {"stability", stability_json(r.stability)},
      {"target", constants_json(r.target)},
      {"achieved", constants_json(r.achieved)},
      {"rel_error", {{"C11", r.rel_error[0]}, {"C12", r.rel_error[1]}, {"C44", r.rel_error[2]}}},
      {"reachable", r.reachable},
      {"reason", r.reachable ? nlohmann::json(nullptr) : nlohmann::json(r.reason)},
      {"parameters", parameters},
      {"iterations", iterations},
      {"elements", r.elements},
      {"bonds", r.bonds},
  };
  return json_text(j);
}

// ---- Reachable domain -------------------------------------------------------------------------

DomainMap domain_map(const Config& base, const DomainOptions& options) {
  const Config c = fit_cell_config(base);
  const double safety = c.get_real("dynamics.safety_factor");
  const double modulus = c.get_real("bonds.modulus");
  const Assembly assembly = build_assembly(c);
  const BondFabric fabric = crystal_bond_fabric(assembly.system);
  const Mat3 g = assembly.system.model.grain_g.empty() ? Mat3::Identity() : assembly.system.model.grain_g.front();
  DomainMap map;
  const auto add = [&](AxisSet axes, double aspect, double ratio, bool probe, const Mat6& C) {
    const CubicFit f = fit_cubic(C);
    map.points.push_back({axes, aspect, ratio, probe, f.C11, f.C12, f.C44, f.residual});
  };
  for (AxisSet axes : {AxisSet::u100, AxisSet::u111})
    for (double aspect : options.aspects) {
      const AffineParts parts = affine_parts(fabric, axes, aspect);
      for (double ratio : options.stiffness_ratios) add(axes, aspect, ratio, false, parts.at(modulus, ratio));
    }
  for (const DomainSample& d : options.probes) {
    const PairModel p = pair_family(d.axes, d.aspect, modulus, d.stiffness_ratio);
    const ElasticReport r = measure_elastic(apply_pair_model(assembly.system, p, safety), probe_settings(c));
    add(d.axes, d.aspect, d.stiffness_ratio, true, rotate_voigt_stiffness(r.C_sample, g));
  }
  return map;
}

void write_domain_csv(const DomainMap& map, const std::filesystem::path& path) {
  std::string text =
      "normal_axes,shear_axes,aspect,stiffness_ratio,method,C11_Pa,C12_Pa,C44_Pa,C12_over_C11,C44_over_C11,zener,"
      "cubic_residual\n";
  for (const DomainPoint& p : map.points) {
    const AxisSet shear = p.axes == AxisSet::u100 ? AxisSet::u111 : AxisSet::u100;
    text += fmt::format("{},{},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                        axes_name(p.axes), axes_name(shear), p.aspect, p.stiffness_ratio, p.probe ? "probe" : "affine",
                        p.C11, p.C12, p.C44, p.C12 / p.C11, p.C44 / p.C11, 2 * p.C44 / (p.C11 - p.C12), p.residual);
  }
  write_file_atomically(path, text);
}

}  // namespace demcp
