// SPDX-License-Identifier: MIT
#include "demcp/analysis/localisation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <utility>

#include <Eigen/Eigenvalues>

#include "demcp/analysis/disjoint_sets.hpp"

namespace demcp {

std::vector<std::uint8_t> mark_largest(std::span<const double> values, double fraction) {
  std::vector<std::uint8_t> marked(values.size(), 0);
  if (values.empty()) return marked;
  const auto keep = std::clamp<std::size_t>(static_cast<std::size_t>(fraction * static_cast<double>(values.size())),
                                            1, values.size());
  std::vector<double> sorted(values.begin(), values.end());
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(keep - 1), sorted.end(),
                   std::greater<>());
  const double threshold = sorted[keep - 1];
  for (std::size_t e = 0; e < values.size(); ++e) marked[e] = values[e] >= threshold;
  return marked;
}

Clusters find_clusters(std::span<const std::uint8_t> marked, std::span<const std::uint32_t> i,
                       std::span<const std::uint32_t> j) {
  DisjointSets sets(marked.size());
  for (std::size_t b = 0; b < i.size(); ++b)
    if (marked[i[b]] && marked[j[b]]) sets.join(i[b], j[b]);
  // Number the clusters by size, largest first; equal sizes in the order of their lowest element (the
  // order in which the ascending scan meets their roots, kept by the stable sort).
  std::vector<std::uint32_t> roots;
  std::vector<std::uint8_t> seen(marked.size(), 0);
  for (std::uint32_t e = 0; e < marked.size(); ++e)
    if (marked[e] && !std::exchange(seen[sets.root(e)], 1)) roots.push_back(sets.root(e));
  std::stable_sort(roots.begin(), roots.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return sets.root_size(a) > sets.root_size(b); });
  std::vector<std::uint32_t> index_of_root(marked.size(), Clusters::none);
  Clusters c;
  for (std::uint32_t k = 0; k < roots.size(); ++k) {
    index_of_root[roots[k]] = k;
    c.size.push_back(sets.root_size(roots[k]));
  }
  c.of_element.assign(marked.size(), Clusters::none);
  for (std::uint32_t e = 0; e < marked.size(); ++e)
    if (marked[e]) c.of_element[e] = index_of_root[sets.root(e)];
  return c;
}

PrincipalExtents principal_extents(std::span<const Vec3> points) {
  PrincipalExtents p;
  if (points.empty()) return p;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : points) mean += x;
  mean /= static_cast<double>(points.size());
  Mat3 covariance = Mat3::Zero();
  for (const Vec3& x : points) covariance += (x - mean) * (x - mean).transpose();
  covariance /= static_cast<double>(points.size());
  // Eigen returns the eigenvalues of a self-adjoint matrix in increasing order.
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  p.sigma = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  p.axes = eigen.eigenvectors();
  return p;
}

Localisation localise(std::span<const double> values, double fraction, std::span<const std::uint32_t> i,
                      std::span<const std::uint32_t> j, std::span<const Vec3> x, std::uint64_t seed) {
  Localisation l;
  const std::vector<std::uint8_t> marked = mark_largest(values, fraction);
  l.marked = static_cast<std::size_t>(std::count(marked.begin(), marked.end(), 1));
  const Clusters c = find_clusters(marked, i, j);
  l.clusters = c.size.size();
  l.largest = c.size.empty() ? 0 : c.size[0];
  std::vector<Vec3> largest;
  for (std::size_t e = 0; e < marked.size(); ++e)
    if (c.of_element[e] == 0) largest.push_back(x[e]);
  l.extents = principal_extents(largest);

  std::vector<std::uint8_t> random_marks(marked.size(), 0);
  std::fill_n(random_marks.begin(), l.marked, 1);
  std::shuffle(random_marks.begin(), random_marks.end(), std::mt19937_64(seed));
  const Clusters control = find_clusters(random_marks, i, j);
  l.control_clusters = control.size.size();
  l.control_largest = control.size.empty() ? 0 : control.size[0];
  return l;
}

}  // namespace demcp
