// SPDX-License-Identifier: MIT
#include "demcp/simulation/frames.hpp"

#include "demcp/bonds/network.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/simulation/slip_outputs.hpp"

namespace demcp {

void write_frame(const std::filesystem::path& path, const System& s, const ElementFields& f) {
  const Elements& e = s.elements;
  const Bonds& B = s.bonds;
  const std::size_t n = e.size(), m = B.size();
  std::vector<double> xyz(3 * n), disp(3 * n), vel(3 * n);
  std::vector<std::int32_t> grain(n), coordination(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      xyz[3 * k + static_cast<std::size_t>(c)] = e.x[k][c];
      disp[3 * k + static_cast<std::size_t>(c)] = e.x[k][c] - e.x_ref[k][c];
      vel[3 * k + static_cast<std::size_t>(c)] = e.v[k][c];
    }
    grain[k] = e.grain[k];
    coordination[k] = f.coordination[k];
  }
  // Bonds crossing a periodic boundary would be drawn across the cell, so frames show open bonds only.
  std::vector<std::int64_t> lines;
  std::vector<double> normal_stress, shear_stress;
  std::vector<std::int32_t> state, reformed;
  lines.reserve(2 * m);
  for (std::uint32_t b = 0; b < m; ++b) {
    if (B.image[b] != std::array<std::int8_t, 3>{0, 0, 0}) continue;
    lines.push_back(B.i[b]);
    lines.push_back(B.j[b]);
    const double area = bond_section(bond_radius(s, b)).area;
    normal_stress.push_back(bond_normal_force(s, b) / area);
    shear_stress.push_back(B.fs[b].norm() / area);
    state.push_back(static_cast<std::int32_t>(B.state[b]));
    reformed.push_back(B.times_reformed[b]);
  }
  std::vector<VtuField> point_fields = {{"radius", 1, e.radius.data()},
                                        {"displacement", 3, disp.data()},
                                        {"velocity", 3, vel.data()},
                                        {"d2min", 1, f.d2min.data()},
                                        {"d2min_affine", 1, f.d2min_affine.data()},
                                        {"green_lagrange_strain", 9, f.green_strain.data()},
                                        {"shear_strain", 1, f.shear_strain.data()},
                                        {"volumetric_strain", 1, f.volumetric_strain.data()}};
  std::vector<std::vector<double>> slip_storage;
  for (const VtuField& field : slip_frame_fields(s, slip_storage)) point_fields.push_back(field);
  write_vtu(path, n, xyz.data(), point_fields,
            {{"grain", 1, grain.data()}, {"coordination", 1, coordination.data()}}, lines.size() / 2,
            lines.data(), {{"normal_stress", 1, normal_stress.data()}, {"shear_stress", 1, shear_stress.data()}},
            {{"state", 1, state.data()}, {"times_reformed", 1, reformed.data()}});
}

}  // namespace demcp
