// SPDX-License-Identifier: MIT
#include "demcp/simulation/fields.hpp"

#include <array>

#include "demcp/analysis/local_strain.hpp"
#include "demcp/backend/parallel.hpp"
#include "demcp/bonds/network.hpp"

namespace demcp {

namespace {
Mat3 macroscopic_gradient(const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x) {
  Vec3 c_ref = Vec3::Zero(), c = Vec3::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    c_ref += x_ref[k];
    c += x[k];
  }
  c_ref /= static_cast<double>(x.size());
  c /= static_cast<double>(x.size());
  Mat3 V = Mat3::Zero(), W = Mat3::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3 X = x_ref[k] - c_ref, y = x[k] - c;
    V += X * X.transpose();
    W += y * X.transpose();
  }
  return W * V.inverse();
}
}  // namespace

ElementFields compute_cage_fields(const Cages& cages, const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x) {
  const std::size_t n = x.size();
  ElementFields f;
  f.d2min.assign(n, 0);
  f.d2min_affine.assign(n, 0);
  f.green_strain.assign(9 * n, 0);
  f.shear_strain.assign(n, 0);
  f.volumetric_strain.assign(n, 0);
  f.coordination.assign(n, 0);
  f.F_macro = macroscopic_gradient(x_ref, x);
  const BondAdjacency& adj = cages.adj;
  constexpr int max_neighbours = 64;
  backend::for_each_index(static_cast<std::ptrdiff_t>(n), [&](std::ptrdiff_t ei) {
    const auto e = static_cast<std::size_t>(ei);
    std::array<Vec3, max_neighbours> X, y;
    int count = 0;
    for (std::uint32_t k = adj.offset[e]; k < adj.offset[e + 1] && count < max_neighbours; ++k) {
      const std::uint32_t b = adj.entries[k] >> 1;
      const double sign = (adj.entries[k] & 1u) ? -1.0 : 1.0;
      const Vec3 shift = cages.shift.empty() ? Vec3::Zero() : cages.shift[b];
      X[static_cast<std::size_t>(count)] = sign * (x_ref[cages.j[b]] - x_ref[cages.i[b]] + shift);
      y[static_cast<std::size_t>(count)] = sign * (x[cages.j[b]] - x[cages.i[b]] + shift);
      ++count;
    }
    const LocalStrain ls = local_strain(X.data(), y.data(), count);
    f.d2min[e] = ls.d2min;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.green_strain[9 * e + static_cast<std::size_t>(3 * r + c)] = ls.E_green(r, c);
    f.shear_strain[e] = ls.shear_von_mises;
    f.volumetric_strain[e] = ls.volumetric;
    f.d2min_affine[e] = d2min_affine(X.data(), y.data(), count, f.F_macro);
  });
  return f;
}

ElementFields compute_element_fields(const System& s, const std::vector<Vec3>& x_ref, const std::vector<Vec3>& x) {
  const Bonds& B = s.bonds;
  std::vector<Vec3> shift;
  if (s.cell.periodic) {
    shift.resize(B.size());
    for (std::size_t b = 0; b < B.size(); ++b) shift[b] = s.cell.shift(B.image[b]);
  }
  ElementFields f = compute_cage_fields({s.adjacency, B.i, B.j, shift}, x_ref, x);
  f.coordination = coordination(s);
  return f;
}

}  // namespace demcp
