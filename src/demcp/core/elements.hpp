// SPDX-License-Identifier: MIT
// Element store: one array per field (structure of arrays), indexed by element index.
// Elements are spheres (docs/model.md §1); the index order is the spatial (Morton) order set at assembly.
#pragma once
#include <cstdint>
#include <vector>

#include "demcp/core/math.hpp"

namespace demcp {

// What moves an element: the integrator, or a grip at prescribed velocity (docs/model.md §7).
enum class Motion : std::uint8_t { free = 0, grip_bottom = 1, grip_top = 2 };

struct Elements {
  std::vector<Vec3> x;           // position (m)
  std::vector<Vec3> x_ref;       // position at the start of loading, for displacement and strain maps (m)
  std::vector<Vec3> v;           // velocity (m/s)
  std::vector<Vec3> omega;       // angular velocity (rad/s)
  std::vector<Vec3> force;       // resultant force of the last evaluation (N)
  std::vector<Vec3> torque;      // resultant moment of the last evaluation (N m)
  std::vector<double> radius;    // (m)
  std::vector<double> inv_mass;  // 1/m with density scaling applied (1/kg)
  std::vector<double> inv_inertia;  // 1/I, I = 2/5 m R^2 (1/(kg m^2))
  std::vector<std::int32_t> grain;
  std::vector<Motion> motion;

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    x.resize(n);
    x_ref.resize(n);
    v.assign(n, Vec3::Zero());
    omega.assign(n, Vec3::Zero());
    force.assign(n, Vec3::Zero());
    torque.assign(n, Vec3::Zero());
    radius.resize(n);
    inv_mass.resize(n);
    inv_inertia.resize(n);
    grain.assign(n, 0);
    motion.assign(n, Motion::free);
  }
};

}  // namespace demcp
