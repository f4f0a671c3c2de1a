// SPDX-License-Identifier: MIT
#include "demcp/plasticity/slip_systems.hpp"

#include <cmath>

namespace demcp {

namespace {

SlipSystems normalised(const double (&table)[slip_system_count][6]) {
  SlipSystems out;
  for (int a = 0; a < slip_system_count; ++a) {
    out[a].s = Vec3(table[a][0], table[a][1], table[a][2]).normalized();
    out[a].n = Vec3(table[a][3], table[a][4], table[a][5]).normalized();
  }
  return out;
}

// Direction | plane, DAMASK lattice.f90 (FCC_NSLIPSYSTEM ordering).
constexpr double fcc_table[slip_system_count][6] = {
    {0, 1, -1, 1, 1, 1},   {-1, 0, 1, 1, 1, 1},   {1, -1, 0, 1, 1, 1},    // B2 B4 B5
    {0, -1, -1, -1, -1, 1}, {1, 0, 1, -1, -1, 1},  {-1, 1, 0, -1, -1, 1},  // C1 C3 C5
    {0, -1, 1, 1, -1, -1},  {-1, 0, -1, 1, -1, -1}, {1, 1, 0, 1, -1, -1},  // A2 A3 A6
    {0, 1, 1, -1, 1, -1},   {1, 0, -1, -1, 1, -1},  {-1, -1, 0, -1, 1, -1},  // D1 D4 D6
};

// Direction | plane, FEPX's order of (plane)[direction].
constexpr double bcc_table[slip_system_count][6] = {
    {1, 1, 1, 0, 1, -1},   {1, 1, 1, 1, 0, -1},   {1, 1, 1, 1, -1, 0},
    {1, 1, -1, 0, 1, 1},   {1, 1, -1, 1, 0, 1},   {1, 1, -1, 1, -1, 0},
    {1, -1, 1, 0, 1, 1},   {1, -1, 1, 1, 0, -1},  {1, -1, 1, 1, 1, 0},
    {1, -1, -1, 0, 1, -1}, {1, -1, -1, 1, 0, 1},  {1, -1, -1, 1, 1, 0},
};

}  // namespace

const SlipSystems& slip_systems(Lattice lattice) {
  static const SlipSystems fcc = normalised(fcc_table);
  static const SlipSystems bcc = normalised(bcc_table);
  return lattice == Lattice::fcc ? fcc : bcc;
}

SchmidBasis schmid_basis(Lattice lattice) {
  const SlipSystems& sys = slip_systems(lattice);
  SchmidBasis M;
  for (int a = 0; a < slip_system_count; ++a) {
    const Mat3 P = schmid_tensor(sys[a]);
    M.col(a) = mandel(0.5 * (P + P.transpose()));
  }
  return M;
}

SlipMatrix schmid_interaction(Lattice lattice) {
  const SchmidBasis M = schmid_basis(lattice);
  return M.transpose() * M;
}

SlipMatrix hardening_matrix(Lattice lattice, double latent_ratio) {
  const SlipSystems& sys = slip_systems(lattice);
  SlipMatrix h;
  for (int a = 0; a < slip_system_count; ++a)
    for (int b = 0; b < slip_system_count; ++b)
      h(a, b) = std::abs(std::abs(sys[a].n.dot(sys[b].n)) - 1.0) < 1e-12 ? 1.0 : latent_ratio;
  return h;
}

}  // namespace demcp
