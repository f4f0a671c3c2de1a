// SPDX-License-Identifier: MIT
// What the calibration's files share (calibration.hpp is the interface for the rest of the code).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>

#include "demcp/simulation/calibration.hpp"

namespace demcp::calibration_detail {

nlohmann::json constants_json(const CubicTarget& c);
nlohmann::json stability_json(const std::optional<StabilityReport>& r);

// "100" or "111", as the config writes an axis set.
const char* axes_name(AxisSet a);

// Affine C of the family at unit modulus, split as C = normal + shear / stiffness_ratio (eq. 1.1 is
// linear in k_n and k_s), crystal frame.
struct AffineParts {
  Mat6 normal, shear;
  Mat6 at(double modulus, double stiffness_ratio) const { return modulus * (normal + shear / stiffness_ratio); }
};
AffineParts affine_parts(const BondFabric& fabric, AxisSet axes, double aspect);

}  // namespace demcp::calibration_detail
