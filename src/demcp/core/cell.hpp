// SPDX-License-Identifier: MIT
// The simulation cell: open (free surfaces) or fully periodic with cell matrix H (columns = cell vectors).
#pragma once
#include <array>
#include <cstdint>

#include "demcp/core/math.hpp"

namespace demcp {

struct Cell {
  bool periodic = false;
  Mat3 H = Mat3::Identity();  // cell vectors as columns (m); used only when periodic

  double volume() const { return H.determinant(); }
  Vec3 shift(const std::array<std::int8_t, 3>& image) const {
    return H * Vec3(image[0], image[1], image[2]);
  }
};

}  // namespace demcp
