// SPDX-License-Identifier: MIT
#include "demcp/analysis/integrity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace demcp {

Box bounding_box(std::span<const Vec3> x) {
  Box b{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const Vec3& p : x) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

std::size_t count_escaped(std::span<const Vec3> x, std::span<const Motion> motion, const Box& box, double margin) {
  const Vec3 lo = box.lo - Vec3::Constant(margin), hi = box.hi + Vec3::Constant(margin);
  std::size_t n = 0;
  for (std::size_t e = 0; e < x.size(); ++e) {
    if (motion[e] != Motion::free) continue;
    const Vec3& p = x[e];
    // Written so that NaN counts as outside: every comparison with NaN is false.
    const bool inside = (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
    n += !inside;
  }
  return n;
}

PieceCounter::PieceCounter(std::size_t n_elements) : parent_(n_elements), size_(n_elements) {}

std::uint32_t PieceCounter::root(std::uint32_t e) {
  while (parent_[e] != e) {
    parent_[e] = parent_[parent_[e]];
    e = parent_[e];
  }
  return e;
}

Pieces PieceCounter::count(const Bonds& bonds) {
  std::iota(parent_.begin(), parent_.end(), 0u);
  std::fill(size_.begin(), size_.end(), 1u);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    if (bonds.state[b] != BondState::intact) continue;
    std::uint32_t a = root(bonds.i[b]), c = root(bonds.j[b]);
    if (a == c) continue;
    if (size_[a] < size_[c]) std::swap(a, c);
    parent_[c] = a;
    size_[a] += size_[c];
  }
  Pieces p;
  for (std::uint32_t e = 0; e < parent_.size(); ++e) {
    if (parent_[e] != e) continue;
    if (size_[e] == 1) ++p.free_elements;
    else ++p.pieces;
    p.largest = std::max<std::size_t>(p.largest, size_[e]);
  }
  return p;
}

}  // namespace demcp
