// SPDX-License-Identifier: MIT
#include "demcp/simulation/frame_texture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

#include "demcp/crystal/orientation.hpp"
#include "demcp/io/vtu_reader.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

constexpr double kDeg = M_PI / 180.0;

// A quaternion this far from unit length is not an orientation (a frame's Float64 values are unit
// to round-off; single precision would still be within 1e-7).
constexpr double kUnitTolerance = 1e-6;

int axis_index(char axis) {
  if (axis == 'x') return 0;
  if (axis == 'y') return 1;
  if (axis == 'z') return 2;
  throw InputError(fmt::format("--axis {}: the tensile axis must be x, y or z", axis));
}

std::vector<Quat> orientations(const VtuData& d, const std::filesystem::path& path) {
  const auto it = d.point_fields.find("orientation");
  if (it == d.point_fields.end())
    throw InputError(fmt::format(
        "'{}': the frame has no lattice orientations: it has no per-element 'orientation' field (frames of "
        "plasticity.model bonds, or of a demcp older than plasticity.model slip, carry none, and its 'grain' field "
        "numbers the grains without orienting them); write the frames with plasticity.model: slip",
        path.string()));
  const VtuData::Array& a = it->second;
  if (a.components != 4)
    throw InputError(fmt::format("'{}': field 'orientation' has {} components per element; expected 4, a unit "
                                 "quaternion (w, x, y, z)",
                                 path.string(), a.components));
  std::vector<Quat> q(d.n_points);
  for (std::size_t k = 0; k < d.n_points; ++k) {
    const double* v = &a.values[4 * k];
    q[k] = Quat(v[0], v[1], v[2], v[3]);
    const double norm = q[k].norm();
    if (!(std::abs(norm - 1.0) <= kUnitTolerance))
      throw InputError(fmt::format("'{}': element {}: 'orientation' ({}, {}, {}, {}) has length {}, not a unit "
                                   "quaternion",
                                   path.string(), k, v[0], v[1], v[2], v[3], norm));
  }
  return q;
}

// Reference coordinates along the axis: the positions less the displacement since the start of the
// run, so a gauge holds the same elements in every frame of a run.
std::vector<double> axial_positions(const VtuData& d, int axis, const std::filesystem::path& path,
                                    std::string& which) {
  std::vector<double> z(d.n_points);
  const auto it = d.point_fields.find("displacement");
  if (it != d.point_fields.end() && it->second.components != 3)
    throw InputError(fmt::format("'{}': field 'displacement' has {} components per element; expected 3",
                                 path.string(), it->second.components));
  const bool reference = it != d.point_fields.end();
  for (std::size_t k = 0; k < d.n_points; ++k)
    z[k] = d.xyz[3 * k + static_cast<std::size_t>(axis)] -
           (reference ? it->second.values[3 * k + static_cast<std::size_t>(axis)] : 0.0);
  which = reference ? "reference (the frame's positions less its displacement)"
                    : "current (the frame has no displacement field)";
  return z;
}

nlohmann::json grid_json(const texture::DensityGrid& g) {
  nlohmann::json rows = nlohmann::json::array();
  for (int j = 0; j < g.ny; ++j) {
    nlohmann::json row = nlohmann::json::array();
    for (int i = 0; i < g.nx; ++i) {
      const double v = g.mrd[static_cast<std::size_t>(j * g.nx + i)];
      // Four significant digits: far below the kernel estimate's own scatter, and a quarter the size.
      row.push_back(std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(std::stod(fmt::format("{:.4g}", v))));
    }
    rows.push_back(std::move(row));
  }
  return {{"nx", g.nx},         {"ny", g.ny},           {"x0", g.x0}, {"x1", g.x1}, {"y0", g.y0}, {"y1", g.y1},
          {"max_mrd", g.max()}, {"mean_mrd", g.mean()}, {"mrd", rows}};
}

}  // namespace

Mat3 pole_figure_basis(char axis) {
  const int c = axis_index(axis);
  Mat3 b = Mat3::Zero();
  b(0, (c + 1) % 3) = b(1, (c + 2) % 3) = b(2, c) = 1.0;
  return b;
}

FrameTexture frame_texture(const std::filesystem::path& frame, const TextureOptions& o) {
  const int axis = axis_index(o.axis);
  const VtuData d = read_vtu(frame);
  const std::vector<Quat> q = orientations(d, frame);
  FrameTexture t;
  t.frame_elements = d.n_points;
  if (d.n_points == 0) throw InputError(fmt::format("'{}': the frame has no elements", frame.string()));
  const std::vector<double> z = axial_positions(d, axis, frame, t.positions);
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
  if (o.gauge) {
    t.gauge_from = (*o.gauge)[0];
    t.gauge_to = (*o.gauge)[1];
    t.gauge_chosen_by = "--gauge";
  } else {
    // Frames do not mark the extensometer; the middle half lies inside the parallel length of a
    // dog-bone of ASTM E8 proportions (its gauge is 55 % of the length) and of any cylinder.
    const double middle = 0.5 * (*lo + *hi), quarter = 0.25 * (*hi - *lo);
    t.gauge_from = middle - quarter;
    t.gauge_to = middle + quarter;
    t.gauge_chosen_by = "the middle half of the specimen's length (frames do not mark the extensometer)";
  }
  std::vector<Mat3> g;
  std::vector<Vec3> axes;
  const Vec3 e = Vec3::Unit(axis);
  for (std::size_t k = 0; k < d.n_points; ++k) {
    if (!(z[k] >= t.gauge_from && z[k] <= t.gauge_to)) continue;
    g.push_back(sample_to_crystal(q[k]));
    axes.push_back(g.back() * e);
  }
  if (g.empty())
    throw InputError(fmt::format("'{}': no elements in the gauge section {:g} to {:g} m along {} (the elements lie "
                                 "from {:g} to {:g} m); choose --gauge FROM:TO inside",
                                 frame.string(), t.gauge_from, t.gauge_to, o.axis, *lo, *hi));
  t.elements = g.size();
  t.fibre = texture::fibre_fractions(axes, o.fibre_tolerance);
  for (std::size_t k = 0; k < 3; ++k) {
    t.random_fibre[k] = texture::random_family_fraction(texture::kFamilies[k], o.fibre_tolerance);
    t.pole_figures[k] =
        texture::pole_figure(g, texture::kFamilies[k], pole_figure_basis(o.axis), o.half_width, o.pole_figure_cells);
  }
  t.inverse_pole_figure = texture::inverse_pole_figure(axes, o.half_width, o.inverse_pole_figure_cells);
  return t;
}

std::string texture_json(const std::filesystem::path& frame, const FrameTexture& t, const TextureOptions& o) {
  const int c = axis_index(o.axis);
  const std::string names = "xyz";
  nlohmann::json j;
  j["frame"] = frame.string();
  j["elements_in_frame"] = t.frame_elements;
  j["elements"] = t.elements;
  j["tensile_axis"] = std::string(1, o.axis);
  j["gauge"] = {{"from_m", t.gauge_from},
                {"to_m", t.gauge_to},
                {"along", std::string(1, o.axis)},
                {"chosen_by", t.gauge_chosen_by},
                {"positions", t.positions}};
  j["orientations"] = "per-element 'orientation' field: passive unit quaternions (w, x, y, z), sample to crystal";
  j["fibre_tolerance_deg"] = o.fibre_tolerance / kDeg;
  for (std::size_t k = 0; k < 3; ++k) {
    const char* name = texture::family_name(texture::kFamilies[k]);
    j["fibre_fractions"][name] = t.fibre[k];
    j["random_fibre_fractions"][name] = t.random_fibre[k];
    j["pole_figures"][name] = grid_json(t.pole_figures[k]);
  }
  j["pole_figures"]["axes"] = {{"horizontal", std::string(1, names[static_cast<std::size_t>((c + 1) % 3)])},
                               {"vertical", std::string(1, names[static_cast<std::size_t>((c + 2) % 3)])},
                               {"centre", std::string(1, o.axis)}};
  j["inverse_pole_figure"] = grid_json(t.inverse_pole_figure);
  j["inverse_pole_figure"]["corners"] = {
      {"001", {0.0, 0.0}},
      {"101", {texture::equal_area(Vec3(1, 0, 1).normalized()).x(), 0.0}},
      {"111",
       {texture::equal_area(Vec3(1, 1, 1).normalized()).x(), texture::equal_area(Vec3(1, 1, 1).normalized()).y()}}};
  j["kernel"] = {{"type", "von Mises-Fisher"},
                 {"half_width_deg", o.half_width / kDeg},
                 {"kappa", texture::kernel_kappa(o.half_width)}};
  j["projection"] = "equal-area (Lambert azimuthal), upper hemisphere; the unit circle is the equator";
  j["density_unit"] = "m.r.d. (multiples of a random distribution)";
  return j.dump() + '\n';
}

}  // namespace demcp
