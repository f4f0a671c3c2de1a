// SPDX-License-Identifier: MIT
// The elastic constants of an assembly: the probe's set-up, the report and its JSON.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/crystal/affine_stiffness.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/io/json_summary.hpp"
#include "demcp/manybody/voigt.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/simulation/calibration_detail.hpp"
#include "demcp/simulation/resources.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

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

ElasticReport elastic_report(const Config& config, bool with_stability,
                             const std::function<void(const std::string& phase)>& on_phase) {
  const auto phase = [&](const std::string& what) {
    if (on_phase) on_phase(what);
  };
  const Config c = probe_config(config);
  phase("assembling the cell");
  const Assembly a = build_assembly(c);
  phase(fmt::format("probing {} elements, {} bonds (6 strain components)", a.system.elements.size(),
                    a.system.bonds.size()));
  ElasticReport r = measure_elastic(a.system, probe_settings(c));
  if (with_stability) {
    phase("checking stability");
    r.stability = check_stability(a.system);
  }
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
}  // namespace

nlohmann::json calibration_detail::constants_json(const CubicTarget& c) {
  return {{"C11_Pa", c.C11}, {"C12_Pa", c.C12}, {"C44_Pa", c.C44}};
}

nlohmann::json calibration_detail::stability_json(const std::optional<StabilityReport>& r) {
  if (!r) return nullptr;
  return {{"lambda_min_per_s2", r->lambda_min}, {"lambda_max_per_s2", r->lambda_max},
          {"residual_per_s2", r->residual_min}, {"lanczos_iterations", r->iterations},
          {"dofs", r->dofs},                    {"stable", r->stable}};
}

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
      {"stability", calibration_detail::stability_json(r.stability)},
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

}  // namespace demcp
