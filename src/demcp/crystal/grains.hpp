// SPDX-License-Identifier: MIT
// Grains (docs/model.md §2.3): random seeds, nearest-seed (Voronoi) or power-distance (Laguerre) assignment
// of particles to grains, and seeds + orientations read from a Neper .tess file
// (Neper's file-format documentation).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

// count seeds uniform in the box [box_lo, box_hi], a pure function of (seed, seed index).
std::vector<Vec3> random_grain_seeds(int count, Vec3 box_lo, Vec3 box_hi, std::uint64_t seed);

// Index (0-based) of the grain of each point: the seed minimising |x - s|^2 (Voronoi), or the power
// distance |x - s|^2 - w^2 when weights (one per seed) are given (Laguerre; empty weights = Voronoi).
// Ties go to the lower seed index. A uniform grid over the seeds keeps it O(points) for 1e6 x 1000.
std::vector<int> assign_grains(const std::vector<Vec3>& points, const std::vector<Vec3>& seeds,
                               const std::vector<double>& weights);

// Cells of a Neper tessellation: ids (Neper's, 1-based unless *id renumbers them), seed positions and
// weights in the file's length unit, and orientations in this code's passive convention (orientation.hpp);
// orientations is empty when the file has no *ori field.
struct Tessellation {
  std::vector<int> ids;
  std::vector<Vec3> seeds;
  std::vector<double> weights;
  std::vector<Quat> orientations;
};

// Reads **cell (with *id, *seed, *ori) of a Neper .tess 2.x file. *ori descriptors: quaternion,
// euler-bunge (degrees), rodrigues, each with an optional :active/:passive suffix (Neper's default is
// active, the inverse of the passive rotation). A malformed file throws InputError naming the file,
// the line and what was expected.
Tessellation read_neper_tess(const std::string& path);

// Orientations of the grains, one per data line in grain order, from a CSV (or blank-separated) file
// whose header names phi1, Phi, phi2 (Bunge Euler angles in degrees) or w, x, y, z (a unit quaternion,
// w first), in this code's passive convention (orientation.hpp); '#' lines are comments. A malformed
// file throws InputError naming the file and the line.
std::vector<Quat> read_orientation_file(const std::string& path);

}  // namespace demcp
