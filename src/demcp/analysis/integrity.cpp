// SPDX-License-Identifier: MIT
#include "demcp/analysis/integrity.hpp"

#include <algorithm>
#include <cmath>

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

Pieces PieceCounter::count(const Bonds& bonds) {
  sets_.reset();
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (bonds.state[b] == BondState::intact) sets_.join(bonds.i[b], bonds.j[b]);
  Pieces p;
  for (std::uint32_t e = 0; e < sets_.items(); ++e) {
    if (!sets_.is_root(e)) continue;
    const std::size_t size = sets_.root_size(e);
    if (size == 1) ++p.free_elements;
    else ++p.pieces;
    p.largest = std::max(p.largest, size);
  }
  return p;
}

}  // namespace demcp
