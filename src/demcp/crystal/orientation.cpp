// SPDX-License-Identifier: MIT
#include "demcp/crystal/orientation.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "demcp/crystal/counter_hash.hpp"

namespace demcp {

namespace {

Quat with_nonnegative_w(Quat q) {
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

// Voigt index of the symmetric index pair (i, j): 11,22,33,23,13,12 -> 0..5.
constexpr std::array<std::array<int, 3>, 3> kVoigt{{{0, 5, 4}, {5, 1, 3}, {4, 3, 2}}};
constexpr std::array<std::array<int, 2>, 6> kPair{{{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}};

double wrap_two_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return a < 0.0 ? a + two_pi : a;
}

}  // namespace

// Passive Bunge rotation g = Rz(phi2)^T Rx(Phi)^T Rz(phi1)^T is the transpose of the active product
// Rz(phi1) Rx(Phi) Rz(phi2), whose Eigen quaternion equals DAMASK's eu2qu with P
// = -1 (Rowenhorst et al. 2015).
Quat quat_from_bunge(double phi1, double Phi, double phi2) {
  const Quat q(Eigen::AngleAxisd(phi1, Vec3::UnitZ()) * Eigen::AngleAxisd(Phi, Vec3::UnitX()) *
               Eigen::AngleAxisd(phi2, Vec3::UnitZ()));
  return with_nonnegative_w(q);
}

// DAMASK / Rowenhorst qu2eu with P = -1. DAMASK switches to the Phi = 0 / Phi = pi branches when
// q1^2 + q2^2 or q0^2 + q3^2 < 1e-8, which drops rotations of up to 2e-4 rad; here the cut-off is
// eps^2, so the branch is taken only when the dropped angle (< 2 eps) is below rounding, and atan2 of
// the products keeps full accuracy everywhere else.
Vec3 bunge_from_quat(const Quat& qin) {
  const Quat q = with_nonnegative_w(qin);
  const double q0 = q.w(), q1 = q.x(), q2 = q.y(), q3 = q.z();
  const double q03 = q0 * q0 + q3 * q3;
  const double q12 = q1 * q1 + q2 * q2;
  constexpr double tiny = std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  Vec3 eu;
  if (q12 < tiny) {
    eu = Vec3(std::atan2(2.0 * q0 * q3, q0 * q0 - q3 * q3), 0.0, 0.0);
  } else if (q03 < tiny) {
    eu = Vec3(std::atan2(2.0 * q1 * q2, q1 * q1 - q2 * q2), std::numbers::pi, 0.0);
  } else {
    const double chi = std::sqrt(q03 * q12);
    eu = Vec3(std::atan2(q0 * q2 + q1 * q3, q0 * q1 - q2 * q3), std::atan2(2.0 * chi, q03 - q12),
              std::atan2(q1 * q3 - q0 * q2, q0 * q1 + q2 * q3));
  }
  return Vec3(wrap_two_pi(eu[0]), eu[1], wrap_two_pi(eu[2]));
}

Mat3 sample_to_crystal(const Quat& q) { return q.normalized().toRotationMatrix().transpose(); }

// Shoemake, "Uniform random rotations", Graphics Gems III (1992): three uniform numbers give a unit
// quaternion uniform on S^3, i.e. a rotation uniform (Haar) on SO(3).
Quat random_orientation(std::uint64_t seed, std::uint64_t index) {
  using crystal_detail::Stream;
  using crystal_detail::uniform01;
  const double u1 = uniform01(seed, Stream::orientation, index, 0);
  const double u2 = uniform01(seed, Stream::orientation, index, 1);
  const double u3 = uniform01(seed, Stream::orientation, index, 2);
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Quat q(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
               b * std::sin(two_pi * u3));
  return with_nonnegative_w(q);
}

// Voigt stiffness with engineering shear strains equals the tensor components, C_IJ = C_ijkl, so the
// full tensor is rebuilt and every entry of C' is the plain quadruple sum (no symmetry of C assumed).
Mat6 rotate_voigt_stiffness(const Mat6& C, const Mat3& R) {
  std::array<double, 81> t{};
  const auto at = [](int a, int b, int c, int d) { return ((a * 3 + b) * 3 + c) * 3 + d; };
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) t[at(a, b, c, d)] = C(kVoigt[a][b], kVoigt[c][d]);
  Mat6 out;
  for (int I = 0; I < 6; ++I)
    for (int J = 0; J < 6; ++J) {
      const int i = kPair[I][0], j = kPair[I][1], k = kPair[J][0], l = kPair[J][1];
      double s = 0.0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d) s += R(i, a) * R(j, b) * R(k, c) * R(l, d) * t[at(a, b, c, d)];
      out(I, J) = s;
    }
  return out;
}

Mat6 cubic_voigt(double C11, double C12, double C44) {
  Mat6 C = Mat6::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) C(i, j) = (i == j) ? C11 : C12;
    C(i + 3, i + 3) = C44;
  }
  return C;
}

}  // namespace demcp
