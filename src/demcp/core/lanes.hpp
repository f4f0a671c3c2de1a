// SPDX-License-Identifier: MIT
// SIMD lanes for the loops over bonds: one bond per lane, as many lanes as the build target's
// registers hold doubles (2 with SSE2, 4 with AVX2, 8 with AVX-512), from libstdc++'s Parallelism TS
// (std::experimental::simd). The physics laws are templates over the number type, so the same law
// runs on a double (tests, set-up) and on Lanes (the back-end's bond loop); Vec3Lanes gives Lanes
// the few vector operations that those laws use on Eigen's Vec3.
#pragma once
#include <experimental/simd>

#include "demcp/core/math.hpp"

namespace demcp {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;

struct Vec3Lanes {
  Lanes x, y, z;
};

inline Vec3Lanes operator+(const Vec3Lanes& a, const Vec3Lanes& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3Lanes operator-(const Vec3Lanes& a, const Vec3Lanes& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3Lanes operator-(const Vec3Lanes& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3Lanes operator*(const Lanes& k, const Vec3Lanes& a) { return {k * a.x, k * a.y, k * a.z}; }
inline Vec3Lanes operator*(const Vec3Lanes& a, const Lanes& k) { return k * a; }
inline Vec3Lanes& operator+=(Vec3Lanes& a, const Vec3Lanes& b) { return a = a + b; }
inline Vec3Lanes& operator-=(Vec3Lanes& a, const Vec3Lanes& b) { return a = a - b; }

// The same operations by one name for Vec3 and Vec3Lanes, so that a law is written once.
inline double dot(const Vec3& a, const Vec3& b) { return a.dot(b); }
inline Vec3 cross(const Vec3& a, const Vec3& b) { return a.cross(b); }
inline double norm(const Vec3& a) { return a.norm(); }
inline Lanes dot(const Vec3Lanes& a, const Vec3Lanes& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3Lanes cross(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Lanes norm(const Vec3Lanes& a) { return stdx::sqrt(dot(a, a)); }

// Vector type of a number type: Vec3 for double, Vec3Lanes for Lanes.
template <class T> struct Vec3Of;
template <> struct Vec3Of<double> { using type = Vec3; };
template <> struct Vec3Of<Lanes> { using type = Vec3Lanes; };
template <class T> using Vec3T = typename Vec3Of<T>::type;

}  // namespace demcp
