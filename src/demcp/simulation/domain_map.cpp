// SPDX-License-Identifier: MIT
// The reachable domain of the pair family: affine constants over a grid of the family's parameters,
// and relaxed probes at chosen points.
#include <fmt/format.h>

#include "demcp/crystal/cubic_fit.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/simulation/calibration_detail.hpp"

namespace demcp {

using calibration_detail::affine_parts;
using calibration_detail::AffineParts;
using calibration_detail::axes_name;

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
  const int probes = static_cast<int>(options.probes.size());
  for (int k = 0; k < probes; ++k) {
    const DomainSample& d = options.probes[k];
    const PairModel p = pair_family(d.axes, d.aspect, modulus, d.stiffness_ratio);
    if (options.on_probe) options.on_probe(k + 1, probes);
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
