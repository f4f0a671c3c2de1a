// SPDX-License-Identifier: MIT
// `demcp fields REF.vtu CUR.vtu`: the deformation fields between any two saved frames of a run
// (docs/model.md §8). Each element's cage is its bonds that are intact in REF; the fields of CUR against
// REF are the run's own (compute_cage_fields), so REF = the first frame reproduces the run's frames.
#pragma once
#include <cstddef>
#include <filesystem>

#include "demcp/analysis/localisation.hpp"
#include "demcp/core/math.hpp"

namespace demcp {

struct FrameFieldsSummary {
  std::size_t elements = 0;
  std::size_t cage_bonds = 0;        // bonds intact in REF (periodic bonds are not in frames)
  std::size_t cage_bonds_broken = 0;  // of those, failed in CUR
  std::size_t without_cage = 0;      // elements with < 3 cage neighbours: their fields are 0
  Mat3 F_macro = Mat3::Identity();
  double d2min_mean = 0, d2min_max = 0;  // m²
  double shear_strain_mean = 0, shear_strain_max = 0;
  // Where the largest 2 % of shear_strain and of volumetric_strain lie (clusters over the cage bonds at
  // REF's positions): shear bands, dilatation clusters (analysis/localisation.hpp).
  Localisation shear_localisation, volumetric_localisation;
};
inline constexpr double localisation_fraction = 0.02;

// Reads both frames (InputError, exit 2: unreadable, not a demcp frame, other element count or radii),
// writes `out` atomically: CUR's points and bonds with displacement (CUR − REF), d2min, d2min_affine,
// green_lagrange_strain (9 components), shear_strain, volumetric_strain, cage_size, cage_broken,
// coordination (intact bonds in CUR), and radius and grain when CUR has them.
FrameFieldsSummary write_fields_between_frames(const std::filesystem::path& ref, const std::filesystem::path& cur,
                                               const std::filesystem::path& out);

}  // namespace demcp
