// SPDX-License-Identifier: MIT
// The Model: what is simulated (laws and their parameters), immutable during a run.
// How it is computed lives in backend/; the order of one time step lives in dynamics/step.cpp.
#pragma once
#include <cstdint>
#include <vector>

#include "demcp/bonds/failure.hpp"
#include "demcp/core/math.hpp"
#include "demcp/crystal/direction_stiffness.hpp"

namespace demcp {

struct BondModel {
  double modulus = 200e9;          // Ē: k̄n = Ē / (Ri + Rj) (Pa)
  double stiffness_ratio = 2.5;    // k̄n / k̄s
  double radius_multiplier = 0.9;  // λ̄
  double moment_factor = 1.0;      // multiplier on bend and twist stiffness
  double moment_contribution = 1.0;  // β̄
  double tensile_strength = 1.5e9;   // σ_c (Pa)
  double shear_strength = 1.5e9;     // c (Pa)
  StrengthRules rules;
  bool reform = true;
  double reform_limit = 0.3;       // δ_max as a fraction of the pair's mean radius
  double gap_tolerance = 0.1;      // bonding gap as a fraction of the pair's mean radius
  bool rewiring = false;           // bond pairs that come within the gap during deformation (docs/model.md §5)
  int rewiring_interval = 50;      // steps between rewiring searches
};

enum class HardeningScheme : std::uint8_t { none, self, neighbour, next_nearest, exponential };

struct HardeningModel {
  HardeningScheme scheme = HardeningScheme::none;
  double self_increment = 0.016;
  double neighbour_increment = 0.002;
  double alpha = 5.0;
  double h0 = 0.016;
  double cutoff = 1e-5;
  double saturation_strength = 0;  // τ_sat (Pa); 0: none (bonds/failure.hpp hardened_strength)
};

struct DampingModel {
  double local = 0.7;    // PFC local damping α
  double viscous = 0.0;  // viscous damping rate (1/s): F = -viscous m v
};

struct ContactModel {
  bool enabled = false;
  double modulus = 200e9;  // compression-only contact stiffness k = modulus π R̄² / (Ri + Rj)
};

enum class ManyBodyType : std::uint8_t { none, volumetric, local_strain };

// Per-element energy on the best-fit local strain (docs/derivations.md §2.3, docs/model.md §4):
// ΔC = K_v I⊗I + (local_strain only) cubic(dC11, dC12, dC44) in the crystal frame, rotated into each
// grain's sample frame at assembly.
struct ManyBodyModel {
  ManyBodyType type = ManyBodyType::none;
  double K_v = 0;                     // volumetric modulus of the term (Pa)
  double dC11 = 0, dC12 = 0, dC44 = 0;  // cubic ΔC, crystal frame (Pa)
  // Open specimens: element volume Ω_i = (4/3 π R_i³) / solid_fraction, the bulk packing fraction
  // (periodic cells use the cell volume instead). 0.64: random close packing.
  double solid_fraction = 0.64;
};

struct Model {
  BondModel bond;
  HardeningModel hardening;
  DampingModel damping;
  ContactModel contact;
  ManyBodyModel manybody;
  DirectionLaw normal_law;  // direction factor of k̄n in the crystal frame (docs/model.md §4)
  DirectionLaw shear_law;   // direction factor of k̄s
  std::vector<Mat3> grain_g;  // per grain: sample -> crystal rotation g
  // A bond between two grains: the mean of both grains' direction factors (docs/model.md §4), or the
  // factors of the grain of the element whose centre is nearer the bond's contact point.
  enum class BoundaryBonds : std::uint8_t { mean, contact_grain } boundary_bonds = BoundaryBonds::mean;
  double density = 8370.0;
};

}  // namespace demcp
