// SPDX-License-Identifier: MIT
// Fitting the pair model to a cubic target: a surrogate of affine stiffness plus a correction
// learnt from relaxed probes, minimised by Nelder–Mead.
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "demcp/analysis/nelder_mead.hpp"
#include "demcp/crystal/affine_stiffness.hpp"
#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/io/json_summary.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/simulation/calibration_detail.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

using calibration_detail::AffineParts;
using calibration_detail::affine_parts;
using calibration_detail::constants_json;
using calibration_detail::stability_json;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

CubicTarget cubic_constants(const Mat6& C) {
  const CubicFit f = fit_cubic(C);
  return {f.C11, f.C12, f.C44};
}

std::array<double, 3> as_array(const CubicTarget& c) { return {c.C11, c.C12, c.C44}; }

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
  return clamp_to_box(nelder_mead<2>(f, best, 0.1, 60));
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
        "the affine limit (their shear springs only lower C12 - C44) and the relaxation of this random packing "
        "reaches only C12/C44 = {:.2f} at the nearest point; a many-body term is needed (--model manybody)",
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


FitResult fit_pair_model(const CubicTarget& target, const Config& base, const FitOptions& options) {
  require_valid_target(target);
  const Config c = fit_cell_config(base);
  const double safety = c.get_real("dynamics.safety_factor");
  const ProbeSettings settings = probe_settings(c);
  const Assembly assembly = build_assembly(c);
  const BondFabric fabric = crystal_bond_fabric(assembly.system);
  // Prolate lobes along <111> give Z > 1, along <100> Z < 1 (the family's affine stiffness, affine_pair_stiffness).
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
    if (options.on_probe) options.on_probe(probe + 1, options.probe_iterations + 1);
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

}  // namespace demcp
