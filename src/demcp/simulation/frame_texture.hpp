// SPDX-License-Identifier: MIT
// `demcp texture FRAME.vtu` (docs/texture.md): the crystallographic texture of the gauge section of a
// saved frame from its elements' lattice orientations, as fibre fractions, pole figures and the
// inverse pole figure of the tensile axis (analysis/texture.hpp).
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "demcp/analysis/texture.hpp"

namespace demcp {

struct TextureOptions {
  char axis = 'z';  // the tensile axis: a sample axis, z for demcp's tensile rig
  // The gauge section: elements whose reference position along the axis lies in [from, to] (m).
  // Without it, the middle half of the specimen's length.
  std::optional<std::array<double, 2>> gauge;
  double half_width = 5.0 * M_PI / 180.0;       // of the density kernel
  double fibre_tolerance = 15.0 * M_PI / 180.0;  // a fibre: the tensile axis this close to <uvw>
  int pole_figure_cells = 101;                  // across the disc
  int inverse_pole_figure_cells = 40;           // from [001] to [101]
};

struct FrameTexture {
  std::size_t frame_elements = 0;  // in the frame
  std::size_t elements = 0;        // in the gauge section: those analysed
  double gauge_from = 0, gauge_to = 0;
  std::string gauge_chosen_by;    // how [gauge_from, gauge_to] was chosen
  std::string positions;          // which positions placed the elements in it
  std::array<double, 3> fibre{};  // fractions within the tolerance of <100>, <110>, <111>
  std::array<double, 3> random_fibre{};
  std::array<texture::DensityGrid, 3> pole_figures;  // {100}, {110}, {111}
  texture::DensityGrid inverse_pole_figure;
};

// The sample basis of the pole figures, rows (horizontal, vertical, centre): the tensile axis at the
// centre and the other two in cyclic order (z: x, y; x: y, z; y: z, x).
Mat3 pole_figure_basis(char axis);

// Reads the frame and analyses its gauge section. InputError (exit 2) naming the file for an
// unreadable frame, a frame without lattice orientations (no per-element `orientation` field),
// an `orientation` that is not 4 components wide or not a unit quaternion (naming the element),
// and a gauge section without elements.
FrameTexture frame_texture(const std::filesystem::path& frame, const TextureOptions& options);

// texture.json: the inputs and choices, the fibre fractions against a random texture's, and the
// density grids (m.r.d., null outside the figure, rows from the bottom) that scripts/plot_texture.py
// draws.
std::string texture_json(const std::filesystem::path& frame, const FrameTexture& t, const TextureOptions& options);

}  // namespace demcp
