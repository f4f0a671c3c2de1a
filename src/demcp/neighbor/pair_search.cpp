// SPDX-License-Identifier: MIT
#include "demcp/neighbor/pair_search.hpp"

#include <numeric>
#include <stdexcept>

namespace demcp {

namespace detail {
CellGrid build_cell_grid(const std::vector<Vec3>& x, double cutoff, const Cell& cell) {
  CellGrid g;
  Vec3 lo, hi;
  if (cell.periodic) {
    if (!cell.H.isDiagonal(1e-12 * cell.H.norm()))
      throw std::invalid_argument("pair search: periodic cell must be orthorhombic");
    lo = Vec3::Zero();
    hi = cell.H.diagonal();
  } else {
    lo = Vec3::Constant(1e300);
    hi = Vec3::Constant(-1e300);
    for (const Vec3& p : x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (x.empty()) lo = hi = Vec3::Zero();
  }
  for (int k = 0; k < 3; ++k) {
    const double extent = std::max(hi[k] - lo[k], cutoff);
    g.dims[k] = std::max(1, static_cast<int>(extent / cutoff));
    if (cell.periodic && g.dims[k] < 3)
      throw std::invalid_argument("pair search: periodic cell narrower than 3 cutoffs");
    // Cap the grid so memory stays proportional to the number of points.
    g.dims[k] = std::min(g.dims[k], 1 << 10);
    g.inv_size[k] = g.dims[k] / extent;
  }
  g.lo = lo;
  const std::size_t ncell = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  std::vector<std::uint32_t> cell_of(x.size());
  g.start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      double s = (x[i][k] - lo[k]) * g.inv_size[k];
      int ci = static_cast<int>(std::floor(s));
      if (cell.periodic) ci = ((ci % g.dims[k]) + g.dims[k]) % g.dims[k];
      c[k] = std::clamp(ci, 0, g.dims[k] - 1);
    }
    cell_of[i] = static_cast<std::uint32_t>((c[2] * g.dims[1] + c[1]) * g.dims[0] + c[0]);
    ++g.start[cell_of[i] + 1];
  }
  std::partial_sum(g.start.begin(), g.start.end(), g.start.begin());
  g.items.resize(x.size());
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) g.items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}
}  // namespace detail

std::vector<PairCandidate> find_pairs(const std::vector<Vec3>& x, double cutoff, const Cell& cell) {
  std::vector<PairCandidate> pairs;
  for_each_pair(x, cutoff, cell, [&](std::uint32_t i, std::uint32_t j, const Vec3&,
                                     const std::array<std::int8_t, 3>& shift) {
    pairs.push_back({i, j, shift});
  });
  sort_pairs(pairs);
  return pairs;
}

void sort_pairs(std::vector<PairCandidate>& pairs) {
  std::sort(pairs.begin(), pairs.end(), [](const PairCandidate& a, const PairCandidate& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
}

namespace {
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& x) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::uint64_t> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint64_t>((x[i][k] - lo[k]) / extent * 2097151.0);
    key[i] = spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
  }
  std::vector<std::uint32_t> order(x.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace demcp
