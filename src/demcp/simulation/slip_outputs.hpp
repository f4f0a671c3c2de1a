// SPDX-License-Identifier: MIT
// What a run with plasticity.model slip reports (docs/crystal_plasticity.md): per element in the VTU
// frames, and for the gauge section in summary.json.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "demcp/model/system.hpp"
#include "demcp/io/vtu_writer.hpp"
#include "demcp/loading/tensile.hpp"

namespace demcp {

// Per-element fields of a frame: orientation (unit quaternion w, x, y, z, passive, DAMASK convention,
// w ≥ 0), accumulated_slip Σ_α |γ_α| and crss_mean (mean ξ over the systems, Pa), in `storage`
// (which must outlive the returned fields). None when plasticity.model is bonds.
std::vector<VtuField> slip_frame_fields(const System& s, std::vector<std::vector<double>>& storage);

// The mean lattice orientation of the elements whose initial position lies between the
// extensometer's two marker slices, as a unit quaternion (w, x, y, z): the mean of their quaternions
// each taken on the hemisphere of the first's, normalised (Markley's mean to first order in the
// spread, which a crystal rotating by slip keeps small).
Quat gauge_orientation(const System& s, const TensileRig& rig);

// summary.json keys gauge_orientation and plastic_work_J (when plasticity.model is slip).
void add_slip_summary(nlohmann::json& j, const System& s, const TensileRig& rig);

}  // namespace demcp
