// SPDX-License-Identifier: MIT
// The localisation analysis (analysis/localisation.hpp): the marked fraction, clusters of marked
// elements against a breadth-first search, and principal extents against the exact moments of
// point grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include "demcp/analysis/localisation.hpp"

namespace demcp {
namespace {

TEST(MarkLargest, KeepsTheLargestFractionAndTiesAtItsThreshold) {
  std::vector<double> v(100);
  for (int k = 0; k < 100; ++k) v[k] = (k * 37) % 100;  // 0..99 shuffled
  std::vector<std::uint8_t> m = mark_largest(v, 0.05);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(m[k], v[k] >= 95) << k;
  v[0] = 95;  // now 95 appears twice: both kept
  m = mark_largest(v, 0.05);
  EXPECT_EQ(std::count(m.begin(), m.end(), 1), 6);
  m = mark_largest(v, 0.0);  // at least one
  EXPECT_EQ(std::count(m.begin(), m.end(), 1), 1);
  EXPECT_EQ(m[std::max_element(v.begin(), v.end()) - v.begin()], 1);
}

TEST(FindClusters, ChainOfMarkedElements) {
  // 0-1-2-3-4-5-6 with 2 and 6 unmarked: clusters {3, 4, 5} and {0, 1}.
  const std::vector<std::uint32_t> i = {0, 1, 2, 3, 4, 5}, j = {1, 2, 3, 4, 5, 6};
  const std::vector<std::uint8_t> marked = {1, 1, 0, 1, 1, 1, 0};
  const Clusters c = find_clusters(marked, i, j);
  ASSERT_EQ(c.size, (std::vector<std::size_t>{3, 2}));
  const std::uint32_t n = Clusters::none;
  EXPECT_EQ(c.of_element, (std::vector<std::uint32_t>{1, 1, n, 0, 0, 0, n}));
}

TEST(FindClusters, MatchesABreadthFirstSearchOnARandomGraph) {
  std::mt19937_64 rng(7);
  const std::uint32_t n = 2000;
  std::uniform_int_distribution<std::uint32_t> pick(0, n - 1);
  std::vector<std::uint32_t> i, j;
  for (int b = 0; b < 3000; ++b) {
    i.push_back(pick(rng));
    j.push_back(pick(rng));
  }
  std::vector<std::uint8_t> marked(n);
  for (auto& m : marked) m = std::bernoulli_distribution(0.6)(rng);
  const Clusters c = find_clusters(marked, i, j);

  std::vector<std::vector<std::uint32_t>> adjacent(n);
  for (std::size_t b = 0; b < i.size(); ++b)
    if (marked[i[b]] && marked[j[b]]) {
      adjacent[i[b]].push_back(j[b]);
      adjacent[j[b]].push_back(i[b]);
    }
  std::vector<int> seen(n, -1);
  std::vector<std::size_t> sizes;
  for (std::uint32_t e = 0; e < n; ++e) {
    if (!marked[e] || seen[e] >= 0) continue;
    std::queue<std::uint32_t> q;
    q.push(e);
    seen[e] = static_cast<int>(sizes.size());
    std::size_t size = 0;
    while (!q.empty()) {
      const std::uint32_t a = q.front();
      q.pop();
      ++size;
      // Every element of one search must be in one cluster of find_clusters.
      EXPECT_EQ(c.of_element[a], c.of_element[e]);
      for (std::uint32_t b : adjacent[a])
        if (seen[b] < 0) {
          seen[b] = seen[e];
          q.push(b);
        }
    }
    sizes.push_back(size);
    ASSERT_NE(c.of_element[e], Clusters::none);
    EXPECT_EQ(c.size[c.of_element[e]], size);
  }
  std::sort(sizes.rbegin(), sizes.rend());
  EXPECT_EQ(c.size, sizes);
  for (std::uint32_t e = 0; e < n; ++e) EXPECT_EQ(c.of_element[e] == Clusters::none, !marked[e]);
}

TEST(PrincipalExtents, RotatedSheetGivesItsThicknessAndWidthAlongItsAxes) {
  // A grid of m points at spacing h along each axis has variance h²(m² − 1)/12 along it.
  const double h = 0.1;
  const int thin = 3, wide = 21, wider = 31;
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Vec3> x;
  for (int a = 0; a < thin; ++a)
    for (int b = 0; b < wide; ++b)
      for (int c = 0; c < wider; ++c) x.push_back(Vec3(5, -2, 1) + R * (h * Vec3(a, b, c)));
  const PrincipalExtents p = principal_extents(x);
  const auto sigma = [&](int m) { return h * std::sqrt((m * m - 1) / 12.0); };
  EXPECT_NEAR(p.sigma[0], sigma(thin), 1e-12);
  EXPECT_NEAR(p.sigma[1], sigma(wide), 1e-12);
  EXPECT_NEAR(p.sigma[2], sigma(wider), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(p.axes.col(k).dot(R.col(k))), 1.0, 1e-12) << k;
}

}  // namespace
}  // namespace demcp
