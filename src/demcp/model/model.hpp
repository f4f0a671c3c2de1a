// SPDX-License-Identifier: MIT
// The Model: what is simulated (laws and their parameters), immutable during a run.
// How it is computed lives in backend/; the order of one time step lives in dynamics/step.cpp.
// Every default is the parameter table's (config/parameters.cpp), read by the key named beside the
// field; model_from_config (simulation/assembly.hpp) sets the same fields from a run's Config.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "demcp/config/defaults.hpp"
#include "demcp/core/math.hpp"
#include "demcp/crystal/direction_stiffness.hpp"

namespace demcp {

// tan φ of a friction angle in degrees.
double friction_coefficient(double angle_deg);

struct StrengthRules {
  bool break_in_tension = default_bool("bonds.break_in_tension");
  bool break_in_shear = default_bool("bonds.break_in_shear");
  double tan_friction = friction_coefficient(default_real("bonds.friction_angle_deg"));  // τ_c = c - (F_n/A) tan φ
};

struct BondModel {
  double modulus = default_real("bonds.modulus");                    // Ē: k̄n = Ē / (Ri + Rj) (Pa)
  double stiffness_ratio = default_real("bonds.stiffness_ratio");    // k̄n / k̄s
  double radius_multiplier = default_real("bonds.radius_multiplier");  // λ̄
  double moment_factor = default_real("bonds.moment_factor");        // multiplier on bend and twist stiffness
  double moment_contribution = default_real("bonds.moment_contribution");  // β̄
  double tensile_strength = default_real("bonds.tensile_strength");  // σ_c (Pa)
  double shear_strength = default_real("bonds.shear_strength");      // c (Pa)
  StrengthRules rules;
  bool reform = default_bool("bonds.reform");
  double reform_limit = default_real("bonds.reform_limit");    // δ_max as a fraction of the pair's mean radius
  double gap_tolerance = default_real("bonds.gap_tolerance");  // bonding gap as a fraction of the pair's mean radius
  // Bond pairs that come within the gap during deformation (docs/model.md §5), every rewiring_interval steps.
  bool rewiring = default_bool("bonds.rewiring");
  int rewiring_interval = static_cast<int>(default_int("bonds.rewiring_interval"));
};

enum class HardeningScheme : std::uint8_t { none, self, neighbour, next_nearest, exponential };

// The scheme of a hardening.scheme value (none for an unknown name: the reader has checked it).
HardeningScheme hardening_scheme(const std::string& name);

struct HardeningModel {
  HardeningScheme scheme = hardening_scheme(default_string("hardening.scheme"));
  double self_increment = default_real("hardening.self_increment");
  double neighbour_increment = default_real("hardening.neighbour_increment");
  double alpha = default_real("hardening.alpha");
  double h0 = default_real("hardening.h0");
  double cutoff = default_real("hardening.cutoff");
  // τ_sat (Pa); 0: none (bonds/failure.hpp hardened_strength).
  double saturation_strength = default_real("hardening.saturation_strength");
};

struct DampingModel {
  double local = default_real("dynamics.damping");            // PFC local damping α
  double viscous = default_real("dynamics.viscous_damping");  // viscous damping rate (1/s): F = -viscous m v
};

struct ContactModel {
  bool enabled = default_bool("contact.enabled");
  // Compression-only contact stiffness k = modulus π R̄² / (Ri + Rj).
  double modulus = default_real("contact.modulus");
};

enum class ManyBodyType : std::uint8_t { none, volumetric, local_strain };

// The type of a manybody.type value.
ManyBodyType manybody_type(const std::string& name);

// Bulk solid fraction of a packing, for the element volumes of open specimens: the lattice's own
// (π/(3√2) FCC, π√3/8 BCC, π/6 SC), 1 − porosity for a random packing, random close packing (0.64)
// for a packing file.
double bulk_solid_fraction(const std::string& packing_type, double porosity);

// Per-element energy on the best-fit local strain (docs/model.md §4):
// ΔC = K_v I⊗I + (local_strain only) cubic(dC11, dC12, dC44) in the crystal frame, rotated into each
// grain's sample frame at assembly.
struct ManyBodyModel {
  ManyBodyType type = manybody_type(default_string("manybody.type"));
  double K_v = default_real("manybody.K_v");  // volumetric modulus of the term (Pa)
  double dC11 = default_real("manybody.dC11"), dC12 = default_real("manybody.dC12"),
         dC44 = default_real("manybody.dC44");  // cubic ΔC, crystal frame (Pa)
  // Open specimens: element volume Ω_i = (4/3 π R_i³) / solid_fraction (periodic cells use the cell
  // volume instead).
  double solid_fraction = bulk_solid_fraction(default_string("packing.type"), default_real("packing.porosity"));
};

// The direction law of `prefix` ("anisotropy.normal" or "anisotropy.shear") under anisotropy.type.
DirectionLaw direction_law_from_config(const Config& c, const std::string& prefix);

struct Model {
  // A bond between two grains: the mean of both grains' direction factors (docs/model.md §4), or the
  // factors of the grain of the element whose centre is nearer the bond's contact point.
  enum class BoundaryBonds : std::uint8_t { mean, contact_grain };
  // The rule of a grains.boundary_bonds value.
  static BoundaryBonds boundary_bonds_rule(const std::string& name) {
    return name == "mean" ? BoundaryBonds::mean : BoundaryBonds::contact_grain;
  }

  BondModel bond;
  HardeningModel hardening;
  DampingModel damping;
  ContactModel contact;
  ManyBodyModel manybody;
  // Direction factors of k̄n and k̄s in the crystal frame (docs/model.md §4).
  DirectionLaw normal_law = direction_law_from_config(table_defaults(), "anisotropy.normal");
  DirectionLaw shear_law = direction_law_from_config(table_defaults(), "anisotropy.shear");
  std::vector<Mat3> grain_g;  // per grain: sample -> crystal rotation g (set at assembly)
  BoundaryBonds boundary_bonds = boundary_bonds_rule(default_string("grains.boundary_bonds"));
  double density = default_real("material.density");
};

}  // namespace demcp
