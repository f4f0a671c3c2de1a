// SPDX-License-Identifier: MIT
#include "demcp/packing/specimen.hpp"

#include <cmath>

namespace demcp {

double SpecimenGeometry::fillet_length() const {
  const double dr = 0.5 * (grip_diameter - gauge_diameter);
  const double r = fillet_radius;
  return dr >= r ? r : std::sqrt(r * r - (r - dr) * (r - dr));
}

double SpecimenGeometry::total_length() const {
  switch (shape) {
    case SpecimenShape::dogbone: return gauge_length + 2.0 * (fillet_length() + grip_length);
    case SpecimenShape::cylinder: return gauge_length;
    case SpecimenShape::box:
    case SpecimenShape::periodic: return size.z();
  }
  return 0;
}

double SpecimenGeometry::radius_at(double z) const {
  const double a = std::abs(z);
  if (shape == SpecimenShape::cylinder || a <= 0.5 * gauge_length) return 0.5 * gauge_diameter;
  const double into_fillet = a - 0.5 * gauge_length;
  if (into_fillet < fillet_length()) {
    const double r = fillet_radius;
    return 0.5 * gauge_diameter + r - std::sqrt(r * r - into_fillet * into_fillet);
  }
  return 0.5 * grip_diameter;
}

bool SpecimenGeometry::contains(const Vec3& p) const {
  const double half = 0.5 * total_length();
  if (shape == SpecimenShape::box || shape == SpecimenShape::periodic)
    return std::abs(p.x()) <= 0.5 * size.x() && std::abs(p.y()) <= 0.5 * size.y() && std::abs(p.z()) <= half;
  if (std::abs(p.z()) > half) return false;
  const double r = radius_at(p.z());
  return p.x() * p.x() + p.y() * p.y() <= r * r;
}

double SpecimenGeometry::gauge_area() const {
  if (shape == SpecimenShape::box || shape == SpecimenShape::periodic) return size.x() * size.y();
  return 0.25 * M_PI * gauge_diameter * gauge_diameter;
}

Vec3 SpecimenGeometry::bounding_box() const {
  switch (shape) {
    case SpecimenShape::dogbone: return {grip_diameter, grip_diameter, total_length()};
    case SpecimenShape::cylinder: return {gauge_diameter, gauge_diameter, gauge_length};
    case SpecimenShape::box:
    case SpecimenShape::periodic: return size;
  }
  return size;
}

Packing carve(const Packing& packing, const SpecimenGeometry& shape) {
  const Vec3 centre = 0.5 * packing.cell.H.diagonal();
  Packing out;
  for (std::size_t i = 0; i < packing.x.size(); ++i) {
    const Vec3 p = packing.x[i] - centre;
    if (shape.contains(p)) {
      out.x.push_back(p);
      out.radius.push_back(packing.radius[i]);
    }
  }
  out.cell.periodic = false;
  out.cell.H = shape.bounding_box().asDiagonal();
  return out;
}

}  // namespace demcp
