// SPDX-License-Identifier: MIT
// Writes a small valid checkpoint (3 elements, 2 bonds, periodic cell, loading state) to argv[1]: the
// seed that lets fuzz_checkpoint start past the magic and header checks.
#include <cstdio>
#include <exception>

#include "demcp/io/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.bin\n", argv[0]);
    return 2;
  }
  using demcp::Vec3;
  demcp::CheckpointData d;
  demcp::Elements& e = d.elements;
  e.resize(3);
  for (int k = 0; k < 3; ++k) {
    e.x[k] = Vec3(1e-4 * k, 0, 0);
    e.x_ref[k] = e.x[k];
    e.v[k] = Vec3(0, 0, 1e-3 * k);
    e.radius[k] = 5e-5;
    e.inv_mass[k] = 1.0 / 4.1e-9;
    e.inv_inertia[k] = 1.0 / (0.4 * 4.1e-9 * 2.5e-9);
    e.grain[k] = k % 2;
  }
  e.motion[0] = demcp::Motion::grip_bottom;
  e.motion[2] = demcp::Motion::grip_top;
  demcp::Bonds& b = d.bonds;
  for (std::uint32_t k = 0; k < 2; ++k) {
    b.i.push_back(k);
    b.j.push_back(k + 1);
    b.image.push_back({0, 0, static_cast<std::int8_t>(k)});
    b.gap0.push_back(0);
    b.kn.push_back(1e16);
    b.ks.push_back(5e15);
    b.tensile_strength.push_back(1.5e9);
    b.shear_strength.push_back(1.5e9);
    b.rest_length.push_back(1e-4);
    b.branch_prev.push_back(Vec3(1e-4, 0, 0));
    b.ref_branch.push_back(Vec3(1e-4, 0, 0));
    b.fs.push_back(Vec3(0, 1e-3, 0));
    b.mt.push_back(1e-9);
    b.mb.push_back(Vec3(0, 0, 1e-9));
    b.slip.push_back(Vec3(0, 1e-9, 0));
    b.times_reformed.push_back(static_cast<std::uint16_t>(k));
    b.state.push_back(demcp::BondState::intact);
  }
  d.cell.periodic = true;
  d.cell.H = 3e-4 * demcp::Mat3::Identity();
  d.dt = 1e-9;
  d.time = 1e-6;
  d.step = 1000;
  d.counters.broken_tension = 1;
  d.config_hash = 0x0123456789abcdefULL;
  d.rng_state = 42;
  d.loading_state = {1.5e8, 0.01};
  d.loading_ids = {0, 2};
  d.run_state_json = R"({"peak_stress": 1.5e8})";
  try {
    demcp::write_checkpoint(argv[1], d);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}
