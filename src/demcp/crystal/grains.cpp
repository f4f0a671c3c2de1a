// SPDX-License-Identifier: MIT
#include "demcp/crystal/grains.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "demcp/crystal/counter_hash.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

std::vector<Vec3> random_grain_seeds(int count, Vec3 box_lo, Vec3 box_hi, std::uint64_t seed) {
  if (count < 0) throw InputError(fmt::format("grain seeds: count must be >= 0, got {}", count));
  if ((box_hi - box_lo).minCoeff() < 0.0) throw InputError("grain seeds: box_hi must not be below box_lo");
  using crystal_detail::Stream;
  using crystal_detail::uniform01;
  std::vector<Vec3> seeds(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k)
      seeds[i][k] = box_lo[k] + (box_hi[k] - box_lo[k]) * uniform01(seed, Stream::grain_seed, i, k);
  return seeds;
}

namespace {

// Uniform grid of about one seed per cell over the seeds' bounding box; seeds of a cell are contiguous.
class SeedGrid {
 public:
  SeedGrid(const std::vector<Vec3>& seeds, const std::vector<double>& weights) : seeds_(seeds), weights_(weights) {
    lo_ = seeds[0];
    Vec3 hi = seeds[0];
    for (const Vec3& s : seeds) {
      lo_ = lo_.cwiseMin(s);
      hi = hi.cwiseMax(s);
    }
    const Vec3 extent = hi - lo_;
    const double largest = std::max(extent.maxCoeff(), std::numeric_limits<double>::min());
    // Cell edge from the volume per seed, over the non-degenerate extents only (seeds may lie on a plane).
    double volume = 1.0;
    int dims = 0;
    for (int k = 0; k < 3; ++k)
      if (extent[k] > 1e-12 * largest) {
        volume *= extent[k];
        ++dims;
      }
    // Floors and the minimum of one cell per axis can leave many more cells than seeds on flat boxes;
    // coarsen until there are at most two cells per seed.
    double edge = dims == 0 ? largest : std::pow(volume / static_cast<double>(seeds.size()), 1.0 / dims);
    for (;;) {
      std::size_t cells = 1;
      for (int k = 0; k < 3; ++k) {
        n_[k] = extent[k] > 1e-12 * largest ? std::max(1, static_cast<int>(extent[k] / edge)) : 1;
        h_[k] = extent[k] > 1e-12 * largest ? extent[k] / n_[k] : 1.0;
        cells *= static_cast<std::size_t>(n_[k]);
      }
      if (cells <= 2 * seeds.size()) break;
      edge *= 1.25;
    }
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    std::vector<int> cell_of(seeds.size());
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      cell_of[s] = flat(cell_index(seeds[s]));
      ++start_[cell_of[s] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(seeds.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t s = 0; s < seeds.size(); ++s) order_[fill[cell_of[s]]++] = static_cast<int>(s);
    for (double w : weights) max_w2_ = std::max(max_w2_, w * w);
  }

  // Search rings of cells of growing Chebyshev radius around the point's (clamped) cell until no
  // unvisited seed can beat the best power distance: every unvisited seed lies beyond one face of the
  // visited block, so its power distance is at least dist(face)^2 - max w^2.
  int nearest(const Vec3& x) const {
    const Eigen::Vector3i c = cell_index(x);
    double best = std::numeric_limits<double>::infinity();
    int best_seed = -1;
    for (int r = 0;; ++r) {
      visit_ring(c, r, x, best, best_seed);
      double bound = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        if (c[k] - r > 0) bound = std::min(bound, std::max(0.0, x[k] - (lo_[k] + (c[k] - r) * h_[k])));
        if (c[k] + r + 1 < n_[k]) bound = std::min(bound, std::max(0.0, lo_[k] + (c[k] + r + 1) * h_[k] - x[k]));
      }
      if (bound == std::numeric_limits<double>::infinity() || best <= bound * bound - max_w2_) return best_seed;
    }
  }

 private:
  Eigen::Vector3i cell_index(const Vec3& x) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k) {
      const double f = std::floor((x[k] - lo_[k]) / h_[k]);
      c[k] = static_cast<int>(std::clamp(f, 0.0, static_cast<double>(n_[k] - 1)));
    }
    return c;
  }
  int flat(const Eigen::Vector3i& c) const { return (c[2] * n_[1] + c[1]) * n_[0] + c[0]; }

  void visit_cell(const Eigen::Vector3i& c, const Vec3& x, double& best, int& best_seed) const {
    const int f = flat(c);
    for (int p = start_[f]; p < start_[f + 1]; ++p) {
      const int s = order_[p];
      const double w2 = weights_.empty() ? 0.0 : weights_[s] * weights_[s];
      const double d = (x - seeds_[s]).squaredNorm() - w2;
      if (d < best || (d == best && s < best_seed)) {
        best = d;
        best_seed = s;
      }
    }
  }

  // Cells at Chebyshev distance exactly r from c, inside the grid.
  void visit_ring(const Eigen::Vector3i& c, int r, const Vec3& x, double& best, int& best_seed) const {
    const Eigen::Vector3i lo = (c.array() - r).max(0).matrix();
    const Eigen::Vector3i hi = (c.array() + r).min(Eigen::Array3i(n_[0] - 1, n_[1] - 1, n_[2] - 1)).matrix();
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const int cheb = std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])});
          if (cheb == r) visit_cell(Eigen::Vector3i(i, j, k), x, best, best_seed);
        }
  }

  const std::vector<Vec3>& seeds_;
  const std::vector<double>& weights_;
  Vec3 lo_;
  std::array<int, 3> n_{};
  Vec3 h_;
  std::vector<int> start_;
  std::vector<int> order_;
  double max_w2_ = 0.0;
};

}  // namespace

std::vector<int> assign_grains(const std::vector<Vec3>& points, const std::vector<Vec3>& seeds,
                               const std::vector<double>& weights) {
  if (seeds.empty()) throw InputError("grain assignment: no grain seeds");
  if (!weights.empty() && weights.size() != seeds.size())
    throw InputError(fmt::format("grain assignment: {} weights for {} seeds", weights.size(), seeds.size()));
  const SeedGrid grid(seeds, weights);
  std::vector<int> grain(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) grain[p] = grid.nearest(points[p]);
  return grain;
}

}  // namespace demcp
