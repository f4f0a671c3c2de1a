// SPDX-License-Identifier: MIT
#include "demcp/analysis/texture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace demcp::texture {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Kernels are cut where they have fallen to e^-15 of their peak: a von Mises-Fisher kernel holds
// e^-15 = 3e-7 of its mass beyond that angle, far below any density worth drawing.
constexpr double kKernelCut = 15.0;

// The grid and, per cell inside the figure, the unit direction at its centre.
struct Figure {
  DensityGrid grid;
  std::vector<Vec3> directions;  // nx * ny; only those of cells inside are used
  std::vector<char> inside;
};

Figure make_figure(int nx, int ny, double x0, double y0, double cell, bool (*keep)(const Vec3&)) {
  Figure f;
  f.grid.nx = nx;
  f.grid.ny = ny;
  f.grid.x0 = x0;
  f.grid.y0 = y0;
  f.grid.x1 = x0 + nx * cell;
  f.grid.y1 = y0 + ny * cell;
  const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  f.grid.mrd.assign(cells, 0.0);
  f.directions.assign(cells, Vec3::Zero());
  f.inside.assign(cells, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
      const Vec2 p = f.grid.centre(i, j);
      if (p.squaredNorm() > 1.0) continue;
      const Vec3 u = equal_area_inverse(p);
      if (!keep(u)) continue;
      f.directions[k] = u;
      f.inside[k] = 1;
    }
  return f;
}

// Where the kernel is cut: the cosine of that angle, its sine (no cell is within it of a direction
// further than that below the equator) and how far it reaches in the plane.
struct Cut {
  double cosine, sine, reach;
};
Cut kernel_cut(double kappa) {
  const double c = 1.0 - kKernelCut / kappa;
  if (c <= 0) return {-1.0, 1.0, 4.0};  // a broad kernel: every cell
  return {c, std::sqrt(1.0 - c * c), std::acos(c)};
}

// Adds weight * K(u . d) to the cells inside whose direction u is within the kernel's cut-off of
// the unit direction d (either hemisphere). The cells searched are those within `reach` of d's
// window centre in the plane: the projection never lengthens a path in the upper hemisphere (its
// scale factors are cos(t/2)/sqrt2 and 1/(sqrt2 cos(t/2)), both <= 1 for polar angles t <= 90 deg),
// so an upper d is within its angle of every u; a lower d is within it of -P, P the projection of
// its mirror -d through the equatorial plane, by the same bound on both sides of the equator.
void add_kernel(Figure& f, const Vec3& d, double weight, double kappa, const Cut& cut) {
  if (-d.z() > cut.sine) return;
  const double reach = cut.reach;
  const Vec2 c = d.z() >= 0 ? equal_area(d) : Vec2(-equal_area(-d));
  DensityGrid& g = f.grid;
  const double cell = (g.x1 - g.x0) / g.nx;
  const int i0 = std::max(0, static_cast<int>(std::floor((c.x() - reach - g.x0) / cell)));
  const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((c.x() + reach - g.x0) / cell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((c.y() - reach - g.y0) / cell)));
  const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor((c.y() + reach - g.y0) / cell)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(i);
      if (!f.inside[k]) continue;
      const double cosine = f.directions[k].dot(d);
      if (cosine >= cut.cosine) g.mrd[k] += weight * kernel_density(kappa, cosine);
    }
}

// Scales the kernel sums to m.r.d. and marks the cells outside with NaN.
DensityGrid finish(Figure& f, double scale) {
  for (std::size_t k = 0; k < f.grid.mrd.size(); ++k) f.grid.mrd[k] = f.inside[k] ? f.grid.mrd[k] * scale : kNaN;
  return std::move(f.grid);
}

void require_grid(int n) {
  if (n < 2) throw std::invalid_argument("texture: a density grid needs at least 2 cells across");
}

bool upper_hemisphere(const Vec3& u) { return u.z() >= 0; }
bool in_standard_triangle(const Vec3& u) { return u.z() >= u.x() && u.x() >= u.y() && u.y() >= 0; }

}  // namespace

const std::array<Mat3, 24>& cubic_rotations() {
  static const std::array<Mat3, 24> rotations = [] {
    std::array<Mat3, 24> r;
    std::size_t count = 0;
    const std::array<std::array<int, 3>, 6> permutations{
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    for (const auto& p : permutations)
      for (int signs = 0; signs < 8; ++signs) {
        Mat3 m = Mat3::Zero();
        for (int row = 0; row < 3; ++row) m(row, p[static_cast<std::size_t>(row)]) = (signs >> row) & 1 ? -1.0 : 1.0;
        if (m.determinant() > 0) r[count++] = m;
      }
    return r;
  }();
  return rotations;
}

// Sign changes of the components and their permutations are exactly the 48 operations of m-3m, so
// sorting the absolute values is the reduction.
Vec3 reduce_to_standard_triangle(const Vec3& d) {
  std::array<double, 3> a{std::abs(d.x()), std::abs(d.y()), std::abs(d.z())};
  std::sort(a.begin(), a.end());
  return {a[1], a[0], a[2]};
}

const std::vector<Vec3>& family_directions(Family f) {
  static const std::vector<Vec3> d100{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  static const std::vector<Vec3> d110 = [] {
    std::vector<Vec3> v;
    for (const Vec3& d : {Vec3(1, 1, 0), Vec3(1, -1, 0), Vec3(1, 0, 1), Vec3(1, 0, -1), Vec3(0, 1, 1), Vec3(0, 1, -1)})
      v.push_back(d.normalized());
    return v;
  }();
  static const std::vector<Vec3> d111 = [] {
    std::vector<Vec3> v;
    for (const Vec3& d : {Vec3(1, 1, 1), Vec3(-1, 1, 1), Vec3(1, -1, 1), Vec3(1, 1, -1)}) v.push_back(d.normalized());
    return v;
  }();
  switch (f) {
    case Family::d100: return d100;
    case Family::d110: return d110;
    case Family::d111: break;
  }
  return d111;
}

const char* family_name(Family f) {
  switch (f) {
    case Family::d100: return "100";
    case Family::d110: return "110";
    case Family::d111: break;
  }
  return "111";
}

// In the triangle (0 <= y <= x <= z) the nearest of each family is [001], [101] and [111].
double angle_to_family(const Vec3& d, Family f) {
  const Vec3 r = reduce_to_standard_triangle(d);
  double c = r.z();
  if (f == Family::d110) c = (r.z() + r.x()) / std::numbers::sqrt2;
  if (f == Family::d111) c = (r.x() + r.y() + r.z()) / std::numbers::sqrt3;
  return std::acos(std::min(1.0, c));
}

double random_family_fraction(Family f, double angle) {
  if (!(angle >= 0 && angle <= kPi / 6))
    throw std::invalid_argument("texture: the fibre caps overlap beyond 30 deg; no closed-form fraction");
  return static_cast<double>(family_directions(f).size()) * (1.0 - std::cos(angle));
}

std::array<double, 3> fibre_fractions(const std::vector<Vec3>& axes, double tolerance) {
  if (axes.empty()) throw std::invalid_argument("texture: fibre fractions of no directions");
  std::array<std::size_t, 3> in{0, 0, 0};
  for (const Vec3& a : axes)
    for (std::size_t k = 0; k < kFamilies.size(); ++k)
      if (angle_to_family(a, kFamilies[k]) <= tolerance) ++in[k];
  std::array<double, 3> fraction{};
  for (std::size_t k = 0; k < 3; ++k) fraction[k] = static_cast<double>(in[k]) / static_cast<double>(axes.size());
  return fraction;
}

Vec2 equal_area(const Vec3& u) { return Vec2(u.x(), u.y()) / std::sqrt(1.0 + u.z()); }

Vec3 equal_area_inverse(const Vec2& p) {
  const double z = 1.0 - p.squaredNorm();
  const Vec2 xy = p * std::sqrt(1.0 + z);
  return {xy.x(), xy.y(), z};
}

double kernel_kappa(double half_width) {
  if (!(half_width > 0 && half_width < kPi / 2))
    throw std::invalid_argument("texture: the kernel half-width must lie between 0 and 90 deg");
  return std::numbers::ln2 / (1.0 - std::cos(half_width));
}

// C = kappa / (2 pi (1 - exp(-2 kappa))) makes the integral over the sphere 1; exp(kappa (c - 1))
// never overflows.
double kernel_density(double kappa, double cos_angle) {
  return kappa / (2.0 * kPi * -std::expm1(-2.0 * kappa)) * std::exp(kappa * (cos_angle - 1.0));
}

double DensityGrid::mean() const {
  double sum = 0;
  std::size_t count = 0;
  for (double v : mrd)
    if (!std::isnan(v)) {
      sum += v;
      ++count;
    }
  return count ? sum / static_cast<double>(count) : kNaN;
}

double DensityGrid::max() const {
  double m = kNaN;
  for (double v : mrd)
    if (!std::isnan(v) && !(v <= m)) m = v;
  return m;
}

Vec2 DensityGrid::centre(int i, int j) const {
  const double cell = (x1 - x0) / nx;
  return {x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell};
}

DensityGrid pole_figure(const std::vector<Mat3>& g, Family f, const Mat3& basis, double half_width, int n) {
  require_grid(n);
  if (g.empty()) throw std::invalid_argument("texture: a pole figure of no orientations");
  const double kappa = kernel_kappa(half_width);
  const Cut cut = kernel_cut(kappa);
  Figure fig = make_figure(n, n, -1.0, -1.0, 2.0 / n, upper_hemisphere);
  const std::vector<Vec3>& family = family_directions(f);
  for (const Mat3& gk : g) {
    const Mat3 to_sample = basis * gk.transpose();
    for (const Vec3& c : family) {
      const Vec3 s = to_sample * c;
      // A pole is an axis: both ends, half each.
      add_kernel(fig, s, 0.5, kappa, cut);
      add_kernel(fig, -s, 0.5, kappa, cut);
    }
  }
  return finish(fig, 4.0 * kPi / static_cast<double>(g.size() * family.size()));
}

DensityGrid inverse_pole_figure(const std::vector<Vec3>& axes, double half_width, int n) {
  require_grid(n);
  if (axes.empty()) throw std::invalid_argument("texture: an inverse pole figure of no directions");
  const double kappa = kernel_kappa(half_width);
  const Cut cut = kernel_cut(kappa);
  const double x_end = equal_area(Vec3(1, 0, 1).normalized()).x();  // [101]
  const double y_end = equal_area(Vec3(1, 1, 1).normalized()).y();  // [111]
  const double cell = x_end / n;
  Figure fig = make_figure(n, static_cast<int>(std::ceil(y_end / cell)), 0.0, 0.0, cell, in_standard_triangle);
  for (const Vec3& a : axes) {
    const Vec3 u = a.normalized();
    for (const Mat3& r : cubic_rotations()) {
      const Vec3 d = r * u;
      add_kernel(fig, d, 1.0, kappa, cut);
      add_kernel(fig, -d, 1.0, kappa, cut);  // the inversion
    }
  }
  return finish(fig, 4.0 * kPi / (48.0 * static_cast<double>(axes.size())));
}

std::vector<Vec3> sample_poles(const Mat3& g, Family f, const Mat3& basis) {
  std::vector<Vec3> poles;
  for (const Vec3& c : family_directions(f)) {
    const Vec3 s = basis * g.transpose() * c;
    poles.push_back(s.z() < 0 ? Vec3(-s) : s);
  }
  return poles;
}

}  // namespace demcp::texture
