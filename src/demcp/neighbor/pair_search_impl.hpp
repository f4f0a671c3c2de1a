// SPDX-License-Identifier: MIT
// Template body of for_each_pair (included by pair_search.hpp).
#pragma once
#include <algorithm>
#include <cmath>

namespace demcp {

namespace detail {
struct CellGrid {
  Vec3 lo;
  Vec3 inv_size;
  std::array<int, 3> dims;
  std::vector<std::uint32_t> start;  // CSR over cells
  std::vector<std::uint32_t> items;
};
CellGrid build_cell_grid(const std::vector<Vec3>& x, double cutoff, const Cell& cell);
}  // namespace detail

template <class Visit>
void for_each_pair(const std::vector<Vec3>& x, double cutoff, const Cell& cell, Visit&& visit) {
  const detail::CellGrid g = detail::build_cell_grid(x, cutoff, cell);
  const double cut2 = cutoff * cutoff;
  const Vec3 box = cell.H.diagonal();
  const auto [nx, ny, nz] = g.dims;
  auto wrap = [&](int c, int n, bool& crossed_low, bool& crossed_high) {
    crossed_low = crossed_high = false;
    if (c < 0) { crossed_low = true; return c + n; }
    if (c >= n) { crossed_high = true; return c - n; }
    return c;
  };
  for (int cz = 0; cz < nz; ++cz)
    for (int cy = 0; cy < ny; ++cy)
      for (int cx = 0; cx < nx; ++cx) {
        const int c0 = (cz * ny + cy) * nx + cx;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              int c[3] = {cx + dx, cy + dy, cz + dz};
              const int n[3] = {nx, ny, nz};
              std::array<std::int8_t, 3> shift{0, 0, 0};
              bool skip = false;
              for (int k = 0; k < 3; ++k) {
                if (c[k] >= 0 && c[k] < n[k]) continue;
                if (!cell.periodic) { skip = true; break; }
                bool lo, hi;
                c[k] = wrap(c[k], n[k], lo, hi);
                shift[k] = static_cast<std::int8_t>(hi ? 1 : -1);
              }
              if (skip) continue;
              const int c1 = (c[2] * ny + c[1]) * nx + c[0];
              const Vec3 offset(shift[0] * box[0], shift[1] * box[1], shift[2] * box[2]);
              for (std::uint32_t a = g.start[c0]; a < g.start[c0 + 1]; ++a) {
                const std::uint32_t i = g.items[a];
                for (std::uint32_t b = g.start[c1]; b < g.start[c1 + 1]; ++b) {
                  const std::uint32_t j = g.items[b];
                  // Each unordered pair once: from its lower index, towards the higher one.
                  if (j <= i) continue;
                  const Vec3 branch = x[j] + offset - x[i];
                  if (branch.squaredNorm() < cut2) {
                    visit(i, j, branch, shift);
                  }
                }
              }
            }
      }
}

}  // namespace demcp
