// SPDX-License-Identifier: MIT
// Checks that protect a run's results, as pure functions over the element and bond arrays: elements
// that left the domain, and the pieces the intact bond network has fallen into. The run calls them at
// output intervals (simulation/run_checks.hpp); none allocates after construction.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "demcp/analysis/disjoint_sets.hpp"
#include "demcp/core/bonds.hpp"
#include "demcp/core/elements.hpp"

namespace demcp {

struct Box {
  Vec3 lo, hi;
};

// The smallest axis-aligned box holding every point (lo > hi for no points).
Box bounding_box(std::span<const Vec3> x);

// Free elements (not held by a grip) with a non-finite position or farther than `margin` outside
// `box` along any axis. Grip elements move where the rig puts them and are not counted.
std::size_t count_escaped(std::span<const Vec3> x, std::span<const Motion> motion, const Box& box, double margin);

struct Pieces {
  std::size_t pieces = 0;         // connected groups of two or more elements joined by intact bonds
  std::size_t free_elements = 0;  // elements with no intact bond at all (single-element pieces)
  std::size_t largest = 0;        // elements in the largest piece
};

// Connected components of the graph whose vertices are elements and whose edges are intact bonds,
// by union-find into buffers sized once for n elements.
class PieceCounter {
 public:
  explicit PieceCounter(std::size_t n_elements) : sets_(n_elements) {}
  // Every bond's ends must be < n_elements (as assembly and the checkpoint reader ensure).
  Pieces count(const Bonds& bonds);

 private:
  DisjointSets sets_;
};

}  // namespace demcp
