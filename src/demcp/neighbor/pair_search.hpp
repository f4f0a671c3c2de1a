// SPDX-License-Identifier: MIT
// Pairs of points closer than a cutoff, by a uniform cell grid (open or orthorhombic periodic cell).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "demcp/core/cell.hpp"
#include "demcp/core/math.hpp"

namespace demcp {

struct PairCandidate {
  std::uint32_t i, j;                 // i < j
  std::array<std::int8_t, 3> image;   // branch = x[j] - x[i] + H * image (minimum image)
};

// All pairs with centre distance < cutoff, sorted by (i, j). Periodic cells must be orthorhombic
// and at least 2 cutoffs wide so that the minimum image is the only image within reach.
std::vector<PairCandidate> find_pairs(const std::vector<Vec3>& x, double cutoff, const Cell& cell);

// Sorts pairs by (i, j).
void sort_pairs(std::vector<PairCandidate>& pairs);

// The same search, calling visit(i, j, branch) for each pair instead of storing it; the visiting order
// is deterministic (cell by cell). Used by the packing relaxation, which needs no list.
template <class Visit>
void for_each_pair(const std::vector<Vec3>& x, double cutoff, const Cell& cell, Visit&& visit);

// Permutation that sorts points along a Morton (Z-order) curve, for memory locality.
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& x);

}  // namespace demcp

#include "demcp/neighbor/pair_search_impl.hpp"
