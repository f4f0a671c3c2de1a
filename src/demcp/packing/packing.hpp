// SPDX-License-Identifier: MIT
// Sphere packings (docs/model.md §2.1): random dense packing in a periodic box, regular lattices, and
// packings read from other codes' files. A packing is geometry only; bonding happens later.
#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "demcp/core/cell.hpp"
#include "demcp/core/math.hpp"

namespace demcp {

struct Packing {
  std::vector<Vec3> x;
  std::vector<double> radius;
  Cell cell;  // periodic box the packing was made in (x inside [0, box))
};

struct RandomPackingParams {
  Vec3 box;                 // periodic box edge lengths (m)
  double radius_min, radius_max;
  double porosity = 0.36;   // target 1 - solid fraction
  std::uint64_t seed = 1;
};

// Random positions at reduced radius, grown to full size while overlaps are relaxed away
// (frictionless, geometric Jacobi relaxation; deterministic for a given seed).
Packing random_packing(const RandomPackingParams& p);

enum class LatticeType { sc, fcc, bcc };
// Touching spheres of the given radius on a periodic lattice of cells[0] x cells[1] x cells[2] cells.
Packing lattice_packing(LatticeType type, double radius, const std::array<int, 3>& cells);
double lattice_constant(LatticeType type, double radius);

// Reads `x y z r` per line (Yade SpherePack text export; '#' comments) or a CSV whose header names
// x, y, z and radius (or r). Errors name the file and line (InputError): a value that is not a finite
// number, a radius that is not positive, two spheres closer than half their contact distance (both
// lines).
Packing read_packing_file(const std::string& path);

// Of the pairs of spheres whose centres are closer than half their contact distance, (R_i + R_j)/2,
// the one with the smallest later index j, then smallest i; none if there is no such pair. Residual
// overlaps of a dense packing are a few per cent of the contact distance; one of a half means the
// same sphere written twice or a broken export. O(N log N) time, O(N) memory.
std::optional<std::pair<std::size_t, std::size_t>> find_deep_overlap(const std::vector<Vec3>& x,
                                                                     const std::vector<double>& radius);

// Solid fraction of a packing in its box (overlaps ignored).
double solid_fraction(const Packing& p);

// Uniform double in [0, 1) from a 64-bit generator state, independent of the standard library.
double uniform01(std::uint64_t& state);

}  // namespace demcp
