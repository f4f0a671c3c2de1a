// SPDX-License-Identifier: MIT
// The tensile test (docs/model.md §7): grip regions at fixed opposite axial velocities, stress from the grip
// reaction over the initial minimum gauge area, strain from a gauge extensometer and from the grips.
#pragma once
#include <cstdint>
#include <vector>

#include "demcp/model/system.hpp"
#include "demcp/loading/linear_response.hpp"
#include "demcp/packing/specimen.hpp"

namespace demcp {

// A reversal of the grips' direction (+1 pulling, -1 pushing back): from `from` to `to`, blended by a
// half cosine over the rig's ramp_time from time `since`, so that a turn starts no stress wave, as the
// start-up ramp does not. Pulling from the start by default.
struct GripTurn {
  double since = 0;  // s
  double from = 1;
  double to = 1;
};

struct TensileRig {
  double velocity = 0;        // full axial speed of each grip (m/s)
  double ramp_time = 0;       // time to reach full speed (s)
  double area = 0;            // initial minimum gauge cross-section (m²)
  double grip_gap0 = 0;       // initial distance between the grips' centroids (m)
  double gauge0 = 0;          // initial extensometer length (m)
  std::vector<std::uint32_t> grip_bottom, grip_top;
  std::vector<std::uint32_t> marker_low, marker_high;  // the extensometer's two marker slices
  GripTurn turn;              // the grips' direction (unload-reload)
};

// The surface of the gauge section, for the lateral strain: the elements whose initial centres lie
// between the extensometer's markers and within one mean element diameter of the section's outer
// surface, with their initial offsets from the specimen's axis.
struct LateralGauge {
  std::vector<std::uint32_t> ids;
  std::vector<double> rho0;  // initial radial distance from the axis (m), per id
};

struct TensileReading {
  double strain;       // extensometer (engineering)
  double grip_strain;  // grip displacement over the initial grip gap
  double stress;       // mean of both grips' reactions over the initial gauge area (Pa)
};

// Marks the grip elements (the outer `grip_hold` of each end) and sets their velocities.
TensileRig setup_tensile(System& s, const SpecimenGeometry& g, double velocity, double grip_hold,
                         double ramp_time = 0);
TensileReading read_tensile(const System& s, const TensileRig& rig);

// The gauge's surface elements from the positions at the start of loading (x_ref). `round`: a
// cylinder or dog-bone, whose surface is at the largest radial distance; otherwise a box, whose
// surface is its four side faces. Throws InputError if the gauge section holds no element.
LateralGauge lateral_gauge(const System& s, const TensileRig& rig, bool round);
// Mean over the gauge's surface elements of their radial strain |rho| / |rho0| - 1, with rho the
// offset (x, y) from the axis now: the mean (x, y) of those elements, so a rigid translation or a
// rotation about the axis reads zero.
double lateral_strain(const System& s, const LateralGauge& g);

// The grips' direction at time t, in [-1, 1] (GripTurn).
double grip_direction(const TensileRig& rig, double t);
// Starts a turn at time t from the grips' direction then to `to` (GripTurn).
void turn_grips(TensileRig& rig, double t, double to);
// Grip speed at time t: a half-cosine ramp from 0 to the full speed over ramp_time, then constant,
// times the grips' direction.
double grip_speed(const TensileRig& rig, double t);
// Sets the grip elements' velocities for the coming step (the loading stage of the run loop).
void drive_grips(System& s, const TensileRig& rig);

// The quasi-static limit of the test at a small grip strain: `s` at rest stretched affinely along z
// about the middle of the grips by `grip_strain`, its free elements brought to static equilibrium with
// the grips held (solve_static), then read. Bond failure and rewiring are off. The initial slope of a
// run slow enough to be quasi-static equals this reading's stress over its strain.
TensileReading static_tensile_reading(const System& s, const TensileRig& rig, double grip_strain,
                                      const StaticSettings& settings);

}  // namespace demcp
