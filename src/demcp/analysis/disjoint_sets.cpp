// SPDX-License-Identifier: MIT
#include "demcp/analysis/disjoint_sets.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace demcp {

DisjointSets::DisjointSets(std::size_t n) : parent_(n), size_(n) { reset(); }

void DisjointSets::reset() {
  std::iota(parent_.begin(), parent_.end(), 0u);
  std::fill(size_.begin(), size_.end(), 1u);
}

std::uint32_t DisjointSets::root(std::uint32_t e) {
  while (parent_[e] != e) {
    parent_[e] = parent_[parent_[e]];
    e = parent_[e];
  }
  return e;
}

void DisjointSets::join(std::uint32_t a, std::uint32_t b) {
  a = root(a);
  b = root(b);
  if (a == b) return;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
}

}  // namespace demcp
