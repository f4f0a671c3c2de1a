// SPDX-License-Identifier: MIT
// Direction-dependent bond stiffness (docs/model.md §4): the factor by which a bond's
// per-area stiffness k is multiplied, given the bond's unit direction n in the grain's CRYSTAL frame
// (n = g * n_sample). Every law is invariant under the 48 cubic operations and under n -> -n, and is
// normalised so that its spherical mean is 1, i.e. k is the mean stiffness over directions.
#pragma once
#include <variant>

#include "demcp/core/math.hpp"

namespace demcp {

enum class AxisSet { u100, u111 };           // 3 spheroids along <100> (Z < 1) or 4 along <111> (Z > 1)
enum class SpheroidProfile { lobe, centred };  // lobe: spheroid touching the origin; centred: centred on it
enum class Combiner { max, sum };            // envelope of the spheroids, or their sum

// Spheroid distribution of the paper's Fig. 3 as reconstructed in docs/model.md §4: semi-axis a_i
// along each axis, a_j across it (only eta = a_i / a_j matters after normalisation).
struct SpheroidDistribution {
  AxisSet axes;
  SpheroidProfile profile;
  Combiner combine;
  double a_i;
  double a_j;
};

// Raw radius f(n) of the distribution along the unit crystal-frame direction n.
double spheroid_value(const SpheroidDistribution& d, const Vec3& n_crystal);

// Spherical average of f (20 000-point Fibonacci quadrature; deterministic), the normaliser f_ref (~1e-5 relative).
double spheroid_mean(const SpheroidDistribution& d);

// Lowest-order cubic harmonic, 1 + beta (n1^4 + n2^4 + n3^4 - 3/5); its spherical mean is exactly 1.
// beta < 0 stiffens <111> (Z > 1), beta > 0 stiffens <100> (Z < 1); it is >= 0 for -5/2 <= beta <= 15/4.
double cubic_harmonic_factor(double beta, const Vec3& n_crystal);

// The three laws, each carrying what direction_factor needs precomputed.
struct IsotropicDirection {};
struct SpheroidDirection {
  SpheroidDistribution distribution;
  double inverse_mean;  // 1 / spheroid_mean(distribution)
};
struct CubicHarmonicDirection {
  double beta;
};
using DirectionLaw = std::variant<IsotropicDirection, SpheroidDirection, CubicHarmonicDirection>;

// Validated constructors (InputError on a_i, a_j <= 0 or beta outside [-5/2, 15/4]).
DirectionLaw make_spheroid_law(const SpheroidDistribution& d);
DirectionLaw make_cubic_harmonic_law(double beta);

// Stiffness factor k_bar(n) / k for unit n in the crystal frame; cheap, no allocation (called at every
// bond creation and reformation).
double direction_factor(const DirectionLaw& law, const Vec3& n_crystal);

}  // namespace demcp
