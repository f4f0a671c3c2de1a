// SPDX-License-Identifier: MIT
// The run's integrity checks (analysis/integrity.hpp): escaped elements against the box and margin,
// and connected pieces of the intact bond network against a breadth-first search.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "demcp/analysis/integrity.hpp"

namespace demcp {
namespace {

TEST(BoundingBox, IsTheExtremesPerAxis) {
  const std::vector<Vec3> x = {{1, -2, 3}, {-1, 5, 0}, {0, 0, 7}};
  const Box b = bounding_box(x);
  EXPECT_EQ(b.lo, Vec3(-1, -2, 0));
  EXPECT_EQ(b.hi, Vec3(1, 5, 7));
}

TEST(CountEscaped, CountsFreeElementsBeyondTheMarginOrNotFinite) {
  const Box box{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  const double margin = 0.5;
  const std::vector<Vec3> x = {
      {0.5, 0.5, 0.5},   // inside
      {1.49, 0.5, 0.5},  // outside the box, inside the margin
      {-0.49, 1.4, 1.4},  // the same on three axes
      {1.51, 0.5, 0.5},  // beyond the margin in +x
      {0.5, -0.51, 0.5},  // beyond in -y
      {0.5, 0.5, 3.0},   // beyond in +z
      {NAN, 0.5, 0.5},   // not finite
      {0.5, INFINITY, 0.5},
      {5.0, 5.0, 5.0},   // far out, but held by a grip
  };
  std::vector<Motion> motion(x.size(), Motion::free);
  motion.back() = Motion::grip_top;
  EXPECT_EQ(count_escaped(x, motion, box, margin), 5u);
  EXPECT_EQ(count_escaped(x, motion, box, 10.0), 2u);  // only the non-finite ones remain
}

Bonds bonds_of(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  Bonds b;
  for (auto [i, j] : pairs) {
    b.i.push_back(i);
    b.j.push_back(j);
    b.state.push_back(BondState::intact);
  }
  return b;
}

TEST(PieceCounter, ChainSplitsWhereItsBondsFail) {
  // 0-1-2-3-4-5
  Bonds b = bonds_of({{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  PieceCounter counter(6);
  Pieces p = counter.count(b);
  EXPECT_EQ(p.pieces, 1u);
  EXPECT_EQ(p.free_elements, 0u);
  EXPECT_EQ(p.largest, 6u);
  b.state[2] = BondState::failed;  // 0-1-2 | 3-4-5
  p = counter.count(b);
  EXPECT_EQ(p.pieces, 2u);
  EXPECT_EQ(p.largest, 3u);
  b.state[4] = BondState::failed;  // 0-1-2 | 3-4 | 5
  p = counter.count(b);
  EXPECT_EQ(p.pieces, 2u);
  EXPECT_EQ(p.free_elements, 1u);
  EXPECT_EQ(p.largest, 3u);
}

// Components by breadth-first search over an adjacency list: the reference.
Pieces pieces_by_search(std::size_t n, const Bonds& b) {
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.state[k] == BondState::intact) {
      adj[b.i[k]].push_back(b.j[k]);
      adj[b.j[k]].push_back(b.i[k]);
    }
  std::vector<bool> seen(n, false);
  Pieces p;
  for (std::uint32_t start = 0; start < n; ++start) {
    if (seen[start]) continue;
    std::size_t size = 0;
    std::queue<std::uint32_t> q;
    q.push(start);
    seen[start] = true;
    while (!q.empty()) {
      const std::uint32_t e = q.front();
      q.pop();
      ++size;
      for (std::uint32_t o : adj[e])
        if (!seen[o]) {
          seen[o] = true;
          q.push(o);
        }
    }
    if (size == 1) ++p.free_elements;
    else ++p.pieces;
    p.largest = std::max(p.largest, size);
  }
  return p;
}

TEST(PieceCounter, AgreesWithBreadthFirstSearchOnRandomGraphs) {
  std::uint64_t rng = 12345;
  auto next = [&rng]() {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::uint32_t>(rng >> 33);
  };
  const std::size_t n = 400;
  PieceCounter counter(n);
  // From sparse (many pieces and free elements) to dense (one piece), with a share of failed bonds.
  for (std::size_t m : {50u, 150u, 250u, 400u, 800u}) {
    Bonds b;
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t i = next() % n, j = next() % n;
      if (i == j) continue;
      b.i.push_back(std::min(i, j));
      b.j.push_back(std::max(i, j));
      b.state.push_back(next() % 4 == 0 ? BondState::failed : BondState::intact);
    }
    const Pieces want = pieces_by_search(n, b), got = counter.count(b);
    EXPECT_EQ(got.pieces, want.pieces) << m << " bonds";
    EXPECT_EQ(got.free_elements, want.free_elements) << m << " bonds";
    EXPECT_EQ(got.largest, want.largest) << m << " bonds";
  }
}

}  // namespace
}  // namespace demcp
