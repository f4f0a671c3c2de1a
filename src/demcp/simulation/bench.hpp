// SPDX-License-Identifier: MIT
// The standard throughput problem behind `demcp bench`: a random dense packing carved
// into an open box, bonded with all four bond motions, local damping 0.7, pulled at its grips.
// Set-up and the timed steps are reported apart (docs/performance.md).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "demcp/model/system.hpp"
#include "demcp/loading/tensile.hpp"

namespace demcp {

struct BenchOptions {
  std::size_t elements = 50000;  // target element count of the carved specimen
  int steps = 200;
  int threads = 0;  // 0 = by the problem size (backend/threads.hpp)
  std::uint64_t seed = 1;
  bool manybody = false;  // add the local-strain term (Cu's ΔC): its cost relative to pair-only
};

struct BenchResult {
  std::size_t elements, bonds;
  int steps, threads;
  double wall_s;                // the timed steps only (s)
  double particle_steps_per_s;  // elements × steps / wall_s
  double bytes_per_element;     // Σ capacity × element size over all System arrays, per element
  double setup_s;               // packing, carving, bonding, grips, first force evaluation (s)
  bool manybody;
};

// The standard problem, ready to step: elements in Morton order, bonds made, grips moving, forces
// evaluated once, dt = 0.5 × critical_timestep. With manybody, the local-strain term is on with Cu's
// ΔC of docs/derivations.md §2.3, (17.6, 46.0, 0) GPa (its cost does not depend on the values).
struct BenchProblem {
  System system;
  TensileRig rig;
};
BenchProblem make_bench_problem(std::size_t elements, std::uint64_t seed, bool manybody = false);

// Heap bytes held by the System's arrays (capacity × element size), bonds and scratch included.
std::size_t system_bytes(const System& s);

// Builds the standard problem and times opts.steps steps on opts.threads threads.
BenchResult run_bench(const BenchOptions& opts);

// One JSON object with keys particle_steps_per_s, elements, bonds, steps, threads, wall_s,
// bytes_per_element, setup_s.
std::string bench_json(const BenchResult& r);

// Human-readable lines; the last one is `particle_steps_per_s=<value>`, which scripts read.
std::string bench_text(const BenchResult& r);

}  // namespace demcp
