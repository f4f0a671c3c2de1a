// SPDX-License-Identifier: MIT
// The pair model family of the fit (spheroid laws along <100> or <111>), its settings, and its affine
// stiffness over a cell's bond fabric.
#include <fmt/format.h>

#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/crystal/affine_stiffness.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/simulation/calibration_detail.hpp"

namespace demcp {

const char* calibration_detail::axes_name(AxisSet a) { return a == AxisSet::u111 ? "111" : "100"; }

namespace {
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
    out.emplace_back(key + ".axes", calibration_detail::axes_name(d.axes));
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

calibration_detail::AffineParts calibration_detail::affine_parts(const BondFabric& fabric, AxisSet axes,
                                                                 double aspect) {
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

}  // namespace demcp
