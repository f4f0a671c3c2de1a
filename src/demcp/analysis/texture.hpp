// SPDX-License-Identifier: MIT
// Crystallographic texture of cubic crystals (docs/texture.md): the tensile axis in the standard
// stereographic triangle, fibre fractions, and pole figures and inverse pole figures as orientation
// densities on equal-area grids, in multiples of a random distribution (m.r.d.).
// Orientations come in as passive matrices g (crystal/orientation.hpp: crystal vector = g * sample
// vector); all angles are in radians.
#pragma once
#include <array>
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp::texture {

using Vec2 = Eigen::Vector2d;

// The 24 proper rotations of the cubic point group 432: the signed permutation matrices of
// determinant +1. With the inversion they make the Laue group m-3m of cubic crystals.
const std::array<Mat3, 24>& cubic_rotations();

// A crystal direction moved by m-3m (the 24 rotations and the inversion) into the standard
// stereographic triangle [001]-[101]-[111]: 0 <= y <= x <= z. Its length is kept.
Vec3 reduce_to_standard_triangle(const Vec3& d);

// The crystal direction families of the fibres and pole figures. Each family is listed with one
// direction of each antipodal pair: <100> 3, <110> 6, <111> 4 unit vectors.
enum class Family { d100, d110, d111 };
inline constexpr std::array<Family, 3> kFamilies{Family::d100, Family::d110, Family::d111};
const std::vector<Vec3>& family_directions(Family f);
const char* family_name(Family f);  // "100", "110", "111"

// Angle between the unit crystal direction d and the nearest direction of the family (either sign).
double angle_to_family(const Vec3& d, Family f);

// The fraction of the unit sphere within `angle` of a direction of the family (either sign): for a
// uniformly random direction the chance of being in the fibre. The caps around the 2 * size
// directions are disjoint up to half the smallest angle between them (30 deg, <110>), so the
// fraction is their number times (1 - cos angle) / 2; std::invalid_argument beyond 30 deg.
double random_family_fraction(Family f, double angle);

// Fraction of the unit crystal directions `axes` within `tolerance` of each family, in kFamilies'
// order. std::invalid_argument when `axes` is empty.
std::array<double, 3> fibre_fractions(const std::vector<Vec3>& axes, double tolerance);

// Equal-area (Lambert azimuthal) projection of a unit vector of the upper hemisphere (z >= 0) onto
// the unit disc: (x, y) / sqrt(1 + z). The pole z goes to the centre, the equator to the unit
// circle, and equal areas on the sphere to equal areas on the disc (a disc area A is 2A sr).
Vec2 equal_area(const Vec3& u);
// Its inverse on the closed unit disc.
Vec3 equal_area_inverse(const Vec2& p);

// The density kernel: a von Mises-Fisher distribution on the sphere, K(u) = C exp(kappa (u.p - 1)),
// C normalising it to unit integral. kappa from the half-width at half maximum h:
// kappa = ln 2 / (1 - cos h) (182 for h = 5 deg, a Gaussian of standard deviation 4.2 deg).
double kernel_kappa(double half_width);
double kernel_density(double kappa, double cos_angle);  // 1/sr

// A density on a grid of square cells in the equal-area plane: cell (i, j) has its centre at
// (x0 + (i + 0.5) d, y0 + (j + 0.5) d), d = (x1 - x0) / nx = (y1 - y0) / ny; mrd[j * nx + i] is
// its m.r.d. at the centre, NaN for a cell whose centre lies outside the figure (the disc, the
// triangle). Equal-area cells stand for equal solid angles, so a plain mean over the cells inside
// is the mean density.
struct DensityGrid {
  int nx = 0, ny = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  std::vector<double> mrd;
  double mean() const;  // over the cells inside
  double max() const;
  Vec2 centre(int i, int j) const;
};

// The orientation density of one pole figure: the family's directions of each crystal in the sample
// frame, in the basis whose rows are `basis` (orthonormal, right-handed; its third row, the tensile
// axis, at the centre), both ends of each pole counted (the upper hemisphere shows each pole once),
// on an n x n grid over the unit disc. m.r.d. = 4 pi / (poles) sum of the kernels, so a uniform set
// of orientations gives 1 everywhere. std::invalid_argument for no orientations or n < 2.
DensityGrid pole_figure(const std::vector<Mat3>& g, Family f, const Mat3& basis, double half_width, int n);

// The inverse pole figure of the unit crystal directions `axes` (each crystal's tensile axis): the
// density of their 48 m-3m equivalents over the standard triangle, in the same equal-area plane
// ([001] at the origin, [101] on the x axis), n cells from [001] to [101] (0.54 of the disc's
// radius). A uniform set gives 1 everywhere.
DensityGrid inverse_pole_figure(const std::vector<Vec3>& axes, double half_width, int n);

// The crystal-family poles of one orientation in that sample basis, each as the end in the upper
// hemisphere (what a pole figure shows of it).
std::vector<Vec3> sample_poles(const Mat3& g, Family f, const Mat3& basis);

}  // namespace demcp::texture
