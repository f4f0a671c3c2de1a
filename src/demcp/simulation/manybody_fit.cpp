// SPDX-License-Identifier: MIT
// fit_manybody_model (calibration.hpp): pair part plus local-strain ΔC, fitted mode by mode.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "demcp/backend/backend.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

// The three eigen-moduli of a cubic C: bulk K = (C11 + 2C12)/3, tetragonal C' = (C11 − C12)/2 and
// shear C44. A cubic ΔC is positive semi-definite exactly when all three are >= 0, and on a packing of
// cubic symmetry a ΔC in one mode changes the measured C in that mode only.
using Modes = std::array<double, 3>;

Modes modes(const CubicTarget& c) { return {(c.C11 + 2 * c.C12) / 3, (c.C11 - c.C12) / 2, c.C44}; }

// The share of the target that the pair part carries in its limiting mode; ΔC supplies the rest.
constexpr double kPairShare = 0.9;

CubicTarget constants(const Modes& m) { return {m[0] + 4.0 / 3.0 * m[1], m[0] - 2.0 / 3.0 * m[1], m[2]}; }

std::array<double, 3> relative_errors(const CubicTarget& achieved, const CubicTarget& target) {
  return {achieved.C11 / target.C11 - 1, achieved.C12 / target.C12 - 1, achieved.C44 / target.C44 - 1};
}

double worst(const std::array<double, 3>& e) {
  return std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2])});
}

ManyBodyModel local_strain_term(const Modes& delta) {
  const CubicTarget d = constants(delta);
  ManyBodyModel m;
  m.type = ManyBodyType::local_strain;
  m.dC11 = d.C11;
  m.dC12 = d.C12;
  m.dC44 = d.C44;
  return m;
}

}  // namespace

ManyBodyFitCell manybody_fit_cell(const Config& base) {
  const Config c = fit_cell_config(base);
  ManyBodyFitCell cell{build_assembly(c).system, {}, probe_settings(c), c.get_real("dynamics.safety_factor")};
  cell.paired.model.manybody = ManyBodyModel{};
  backend::refresh_manybody(cell.paired);
  cell.pair_alone = measure_elastic(cell.paired, cell.settings);
  return cell;
}

FitResult fit_manybody_model(const CubicTarget& target, const Config& base, const FitOptions& options) {
  require_valid_target(target);  // before the cell's probe, so a bad target is refused at once
  return fit_manybody_model(target, manybody_fit_cell(base), options);
}

FitResult fit_manybody_model(const CubicTarget& target, const ManyBodyFitCell& cell, const FitOptions& options) {
  require_valid_target(target);
  const double safety = cell.safety;
  const ProbeSettings& settings = cell.settings;
  // The pair part's modulus scaled (C is proportional to it, exactly) to carry kPairShare of the
  // target in its limiting mode, so ΔC starts positive in every mode with room for the corrections.
  const Modes T = modes(target);
  Modes P = modes({cell.pair_alone.crystal.C11, cell.pair_alone.crystal.C12, cell.pair_alone.crystal.C44});
  double scale = INFINITY;
  for (int m = 0; m < 3; ++m) scale = std::min(scale, kPairShare * T[m] / P[m]);
  for (double& p : P) p *= scale;
  System paired = cell.paired;
  paired.model.bond.modulus *= scale;
  for (std::uint32_t b = 0; b < paired.bonds.size(); ++b) reset_bond(paired, b);
  const auto with_term = [&](const ManyBodyModel& term) {
    System s = paired;
    s.model.manybody = term;
    backend::refresh_manybody(s);
    s.dt = safety * critical_timestep(s);
    return s;
  };
  PairModel pair_part{};
  pair_part.modulus = paired.model.bond.modulus;
  pair_part.stiffness_ratio = paired.model.bond.stiffness_ratio;

  FitResult result;
  result.model = "manybody";
  result.target = target;
  result.parameters = pair_part;
  result.elements = paired.elements.size();
  result.bonds = paired.bonds.size();
  // Each mode's measured response to its ΔC: the secant slope over the last two probes, starting
  // from the pair part alone at ΔC = 0.
  Modes delta{}, previous_delta{}, previous_measured = P;
  for (int m = 0; m < 3; ++m) delta[m] = T[m] - P[m];
  double best = INFINITY;
  for (int probe = 0; probe <= options.probe_iterations; ++probe) {
    const ManyBodyModel term = local_strain_term(delta);
    if (options.on_probe) options.on_probe(probe + 1, options.probe_iterations + 1);
    const ElasticReport r = measure_elastic(with_term(term), settings);
    const CubicTarget measured{r.crystal.C11, r.crystal.C12, r.crystal.C44};
    result.iterations.push_back({pair_part, {}, measured, constants(delta)});
    const std::array<double, 3> error = relative_errors(measured, target);
    if (worst(error) < best) {
      best = worst(error);
      result.achieved = measured;
      result.rel_error = error;
      result.manybody = term;
    }
    if (best <= options.converged) break;
    const Modes M = modes(measured);
    Modes next = delta;
    for (int m = 0; m < 3; ++m) {
      const double step = delta[m] - previous_delta[m];
      // Relaxation makes the response less than 1; a flat or noisy secant falls back to 1.
      double slope = std::abs(step) > 1e-3 * T[m] ? (M[m] - previous_measured[m]) / step : 1.0;
      if (!(slope > 0.2 && slope < 2.0)) slope = 1.0;
      // ΔC stays positive semi-definite: a negative mode is carried by the pair springs on average over
      // a packing, not at every element, and made 27 000-element Cu cells unstable at elements of 3 bonds.
      next[m] = std::max(0.0, delta[m] + (T[m] - M[m]) / slope);
    }
    previous_delta = delta;
    previous_measured = M;
    delta = next;
  }

  result.settings = {{"bonds.modulus", fmt::format("{:.17g}", pair_part.modulus)},
                     {"manybody.type", "local_strain"},
                     {"manybody.dC11", fmt::format("{:.17g}", result.manybody.dC11)},
                     {"manybody.dC12", fmt::format("{:.17g}", result.manybody.dC12)},
                     {"manybody.dC44", fmt::format("{:.17g}", result.manybody.dC44)}};
  result.reachable = best <= options.tolerance;
  if (!result.reachable)
    result.reason = fmt::format("the many-body fit did not converge: the best probe misses by C11 {:+.1f} %, "
                                "C12 {:+.1f} %, C44 {:+.1f} % (tolerance {:.0f} %)",
                                100 * result.rel_error[0], 100 * result.rel_error[1], 100 * result.rel_error[2],
                                100 * options.tolerance);
  result.stability = check_stability(with_term(result.manybody));
  if (!result.stability->stable) {
    result.reachable = false;
    const CubicTarget d{result.manybody.dC11, result.manybody.dC12, result.manybody.dC44};
    const Modes dm = modes(d);
    result.reason = fmt::format(
        "the fitted crystal is unstable: the mass-weighted Hessian has an eigenvalue {:.3g} 1/s^2 (largest "
        "{:.3g}); ΔC has K {:.1f}, C' {:.1f}, C44 {:.1f} GPa and its negative part is not carried by the pair "
        "bonds (docs/derivations.md §2.3 stability rule)",
        result.stability->lambda_min, result.stability->lambda_max, dm[0] * 1e-9, dm[1] * 1e-9, dm[2] * 1e-9);
  }
  return result;
}

}  // namespace demcp
