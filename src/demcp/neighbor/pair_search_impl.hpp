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
  const int n[3] = {g.dims[0], g.dims[1], g.dims[2]};
  // Half stencil: the cell itself (pairs a < b) and the 13 neighbours lexicographically after it, so
  // each pair is met exactly once.
  static constexpr int forward[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},  {-1, -1, 1},
                                         {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},
                                         {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
  auto emit = [&](std::uint32_t i, std::uint32_t j, const Vec3& branch, const std::array<std::int8_t, 3>& shift) {
    if (branch.squaredNorm() >= cut2) return;
    if (i < j) {
      visit(i, j, branch, shift);
    } else {
      const std::array<std::int8_t, 3> back{static_cast<std::int8_t>(-shift[0]), static_cast<std::int8_t>(-shift[1]),
                                            static_cast<std::int8_t>(-shift[2])};
      visit(j, i, Vec3(-branch), back);
    }
  };
  for (int cz = 0; cz < n[2]; ++cz)
    for (int cy = 0; cy < n[1]; ++cy)
      for (int cx = 0; cx < n[0]; ++cx) {
        const int c0 = (cz * n[1] + cy) * n[0] + cx;
        const std::uint32_t a0 = g.start[c0], a1 = g.start[c0 + 1];
        for (std::uint32_t a = a0; a < a1; ++a)
          for (std::uint32_t b = a + 1; b < a1; ++b) {
            const std::uint32_t i = g.items[a], j = g.items[b];
            emit(i, j, Vec3(x[j] - x[i]), {0, 0, 0});
          }
        for (const auto& d : forward) {
          int c[3] = {cx + d[0], cy + d[1], cz + d[2]};
          std::array<std::int8_t, 3> shift{0, 0, 0};
          bool skip = false;
          for (int k = 0; k < 3; ++k) {
            if (c[k] >= 0 && c[k] < n[k]) continue;
            // A grid one or two cells wide would meet the same neighbour twice.
            if (!cell.periodic || n[k] < 3) { skip = true; break; }
            shift[static_cast<std::size_t>(k)] = static_cast<std::int8_t>(c[k] < 0 ? -1 : 1);
            c[k] += c[k] < 0 ? n[k] : -n[k];
          }
          if (skip) continue;
          const int c1 = (c[2] * n[1] + c[1]) * n[0] + c[0];
          const Vec3 offset(shift[0] * box[0], shift[1] * box[1], shift[2] * box[2]);
          for (std::uint32_t a = a0; a < a1; ++a) {
            const std::uint32_t i = g.items[a];
            const Vec3 xi = x[i] - offset;
            for (std::uint32_t b = g.start[c1]; b < g.start[c1 + 1]; ++b) {
              const std::uint32_t j = g.items[b];
              emit(i, j, Vec3(x[j] - xi), shift);
            }
          }
        }
      }
}

}  // namespace demcp
