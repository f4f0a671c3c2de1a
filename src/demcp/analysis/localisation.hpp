// SPDX-License-Identifier: MIT
// Where deformation localises (the paper's Figs. 6b and 6c: dilatation clusters, shear bands): the
// elements with the largest values of a field (shear_strain, volumetric_strain, d2min of a frame), the
// clusters they form over the bond network, and the principal extents of a cluster, which tell a
// thin band across the specimen from a compact void or from scatter.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

// 1 for the elements whose value is among the largest `fraction` of all (at least one; every
// element equal to the smallest value kept is kept too), 0 for the rest.
std::vector<std::uint8_t> mark_largest(std::span<const double> values, double fraction);

struct Clusters {
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> of_element;  // cluster of each element, `none` if unmarked
  std::vector<std::size_t> size;          // elements per cluster, largest first (ties: lowest element first)
};

// The connected groups of marked elements, two marked elements being joined when a pair
// (i[b], j[b]) links them (a frame's bonds). Every index must be < marked.size().
Clusters find_clusters(std::span<const std::uint8_t> marked, std::span<const std::uint32_t> i,
                       std::span<const std::uint32_t> j);

struct PrincipalExtents {
  Vec3 sigma = Vec3::Zero();  // standard deviation of the points along each principal axis, smallest first (m)
  Mat3 axes = Mat3::Identity();  // the principal axes as columns, in the same order
};

// The principal axes of a set of points: the eigenvectors of their covariance (divided by the count).
// A sheet of thickness t has sigma[0] = t/√12; a disc of radius R sigma[1] = sigma[2] = R/2.
PrincipalExtents principal_extents(std::span<const Vec3> points);

// The elements with the largest `fraction` of `values`, their clusters over the pairs (i[b], j[b]), and
// the principal extents of the largest cluster at the positions x. The control marks as many elements
// drawn at random (std::shuffle with std::mt19937_64(seed)): the clustering chance gives on the same
// network.
struct Localisation {
  std::size_t marked = 0;
  std::size_t clusters = 0, largest = 0;  // clusters of the marked elements; elements in the largest
  PrincipalExtents extents;               // of the largest cluster
  std::size_t control_clusters = 0, control_largest = 0;
  double mean_size() const { return ratio(marked, clusters); }
  double control_mean_size() const { return ratio(marked, control_clusters); }
  double largest_share() const { return ratio(largest, marked); }
  double control_largest_share() const { return ratio(control_largest, marked); }

 private:
  static double ratio(std::size_t a, std::size_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }
};
Localisation localise(std::span<const double> values, double fraction, std::span<const std::uint32_t> i,
                      std::span<const std::uint32_t> j, std::span<const Vec3> x, std::uint64_t seed = 1);

}  // namespace demcp
