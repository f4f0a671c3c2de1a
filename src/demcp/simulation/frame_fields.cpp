// SPDX-License-Identifier: MIT
#include "demcp/simulation/frame_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "demcp/bonds/network.hpp"
#include "demcp/core/bonds.hpp"
#include "demcp/io/vtu_reader.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/simulation/fields.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

const VtuData::Array& bond_state(const VtuData& d, const std::filesystem::path& path) {
  const auto it = d.cell_fields.find("state");
  if (it == d.cell_fields.end() || it->second.components != 1)
    throw InputError(fmt::format("'{}': no bond 'state' cell array: not a demcp frame", path.string()));
  return it->second;
}

std::vector<Vec3> positions(const VtuData& d) {
  std::vector<Vec3> x(d.n_points);
  for (std::size_t k = 0; k < d.n_points; ++k) x[k] = {d.xyz[3 * k], d.xyz[3 * k + 1], d.xyz[3 * k + 2]};
  return x;
}

std::pair<std::uint32_t, std::uint32_t> key(std::int64_t a, std::int64_t b) {
  return {static_cast<std::uint32_t>(std::min(a, b)), static_cast<std::uint32_t>(std::max(a, b))};
}

std::vector<std::int32_t> as_int(const std::vector<double>& v) { return {v.begin(), v.end()}; }

}  // namespace

FrameFieldsSummary write_fields_between_frames(const std::filesystem::path& ref_path,
                                               const std::filesystem::path& cur_path,
                                               const std::filesystem::path& out) {
  const VtuData ref = read_vtu(ref_path);
  const VtuData cur = read_vtu(cur_path);
  const auto& ref_state = bond_state(ref, ref_path).values;
  const auto& cur_state = bond_state(cur, cur_path).values;
  if (ref.n_points != cur.n_points)
    throw InputError(fmt::format("'{}' has {} elements but '{}' has {}: not frames of the same run",
                                 ref_path.string(), ref.n_points, cur_path.string(), cur.n_points));
  const auto rr = ref.point_fields.find("radius"), cr = cur.point_fields.find("radius");
  if (rr != ref.point_fields.end() && cr != cur.point_fields.end() && rr->second.values != cr->second.values)
    throw InputError(fmt::format("'{}' and '{}' have different element radii: not frames of the same run",
                                 ref_path.string(), cur_path.string()));
  const std::size_t n = ref.n_points;

  // The cages: REF's intact bonds, in REF's line (bond-id) order, as the run's adjacency.
  std::vector<std::uint32_t> bi, bj;
  for (std::size_t b = 0; b < ref.n_lines; ++b)
    if (ref_state[b] == static_cast<double>(BondState::intact)) {
      bi.push_back(static_cast<std::uint32_t>(ref.lines[2 * b]));
      bj.push_back(static_cast<std::uint32_t>(ref.lines[2 * b + 1]));
    }
  const BondAdjacency adj = bond_adjacency(n, bi, bj);

  const std::vector<Vec3> x_ref = positions(ref), x = positions(cur);
  const std::vector<Vec3> no_shift;
  ElementFields f = compute_cage_fields({adj, bi, bj, no_shift}, x_ref, x);

  // CUR's bond states by pair: which cage bonds have failed since REF, and CUR's coordination.
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, bool>> cur_intact(cur.n_lines);
  for (std::size_t b = 0; b < cur.n_lines; ++b) {
    cur_intact[b] = {key(cur.lines[2 * b], cur.lines[2 * b + 1]), cur_state[b] == static_cast<double>(BondState::intact)};
    if (cur_intact[b].second) {
      ++f.coordination[static_cast<std::size_t>(cur.lines[2 * b])];
      ++f.coordination[static_cast<std::size_t>(cur.lines[2 * b + 1])];
    }
  }
  std::sort(cur_intact.begin(), cur_intact.end());
  std::vector<std::int32_t> cage_size(n), cage_broken(n, 0);
  FrameFieldsSummary s;
  s.elements = n;
  s.cage_bonds = bi.size();
  for (std::size_t b = 0; b < bi.size(); ++b) {
    const auto k = key(bi[b], bj[b]);
    // Pairs are unique among a frame's bonds (a pair whose bond failed for good is never bonded again).
    const auto it = std::lower_bound(cur_intact.begin(), cur_intact.end(), k,
                                     [](const auto& entry, const auto& pair) { return entry.first < pair; });
    const bool broken = it != cur_intact.end() && it->first == k && !it->second;
    if (broken) {
      ++s.cage_bonds_broken;
      ++cage_broken[bi[b]];
      ++cage_broken[bj[b]];
    }
  }
  std::vector<double> disp(3 * n);
  for (std::size_t e = 0; e < n; ++e) {
    cage_size[e] = static_cast<std::int32_t>(adj.offset[e + 1] - adj.offset[e]);
    for (int c = 0; c < 3; ++c) disp[3 * e + static_cast<std::size_t>(c)] = x[e][c] - x_ref[e][c];
    if (cage_size[e] < 3) ++s.without_cage;
    s.d2min_mean += f.d2min[e] / static_cast<double>(n);
    s.d2min_max = std::max(s.d2min_max, f.d2min[e]);
    s.shear_strain_mean += f.shear_strain[e] / static_cast<double>(n);
    s.shear_strain_max = std::max(s.shear_strain_max, f.shear_strain[e]);
  }
  s.F_macro = f.F_macro;
  s.shear_localisation = localise(f.shear_strain, localisation_fraction, bi, bj, x_ref);
  s.volumetric_localisation = localise(f.volumetric_strain, localisation_fraction, bi, bj, x_ref);

  std::vector<VtuField> point_fields;
  if (cr != cur.point_fields.end()) point_fields.push_back({"radius", 1, cr->second.values.data()});
  point_fields.insert(point_fields.end(), {{"displacement", 3, disp.data()},
                                           {"d2min", 1, f.d2min.data()},
                                           {"d2min_affine", 1, f.d2min_affine.data()},
                                           {"green_lagrange_strain", 9, f.green_strain.data()},
                                           {"shear_strain", 1, f.shear_strain.data()},
                                           {"volumetric_strain", 1, f.volumetric_strain.data()}});
  std::vector<std::int32_t> coordination(f.coordination.begin(), f.coordination.end()), grain;
  std::vector<VtuIntField> int_fields{{"coordination", 1, coordination.data()},
                                      {"cage_size", 1, cage_size.data()},
                                      {"cage_broken", 1, cage_broken.data()}};
  if (const auto g = cur.point_fields.find("grain"); g != cur.point_fields.end() && g->second.components == 1) {
    grain = as_int(g->second.values);
    int_fields.push_back({"grain", 1, grain.data()});
  }
  const std::vector<std::int32_t> state = as_int(cur_state);
  write_vtu(out, n, cur.xyz.data(), point_fields, int_fields, cur.n_lines, cur.lines.data(), {},
            {{"state", 1, state.data()}});
  return s;
}

}  // namespace demcp
