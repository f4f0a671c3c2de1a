// SPDX-License-Identifier: MIT
// Specimen shapes carved from a packing (docs/model.md §2.2). The tensile axis is z; z = 0 is mid-length.
#pragma once
#include <vector>

#include "demcp/core/math.hpp"
#include "demcp/packing/packing.hpp"

namespace demcp {

enum class SpecimenShape { dogbone, cylinder, box, periodic };

struct SpecimenGeometry {
  SpecimenShape shape = SpecimenShape::dogbone;
  double gauge_diameter = 5e-3;
  double gauge_length = 20e-3;
  double fillet_radius = 5e-3;
  double grip_diameter = 7.5e-3;
  double grip_length = 5e-3;
  Vec3 size = Vec3(4e-3, 4e-3, 8e-3);  // box edges, or the periodic cell

  // Round dog-bone: gauge, circular fillets tangent to the gauge, grips (ASTM E8 proportions).
  double fillet_length() const;
  double total_length() const;
  double radius_at(double z) const;  // dog-bone and cylinder outline radius at axial position z
  bool contains(const Vec3& p) const;
  double gauge_area() const;         // initial minimum cross-section
  Vec3 bounding_box() const;         // edge lengths of the smallest enclosing box
};

// Keeps the elements whose centres lie inside the shape, with the shape centred in the packing box;
// the result is an open (non-periodic) packing centred on the origin.
Packing carve(const Packing& packing, const SpecimenGeometry& shape);

}  // namespace demcp
