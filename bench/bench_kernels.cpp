// SPDX-License-Identifier: MIT
// Micro-benchmarks of the stages of one time step, of the network build and of the per-element
// many-body and strain kernels, on the standard problem of `demcp bench` (docs/performance.md).
// items_per_second counts the loop's own items: bonds for bond kernels, elements otherwise, and
// particle-steps for the whole step.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "demcp/analysis/local_strain.hpp"
#include "demcp/backend/backend.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/bonds/parallel_bond.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/manybody/local_strain_energy.hpp"
#include "demcp/packing/packing.hpp"
#include "demcp/simulation/bench.hpp"


namespace demcp {
namespace {

void set_threads(int threads) { threads::configure_threads(threads); }

// Packing dominates set-up (minutes at 1e5), so each size is built once per process.
const BenchProblem& problem(std::size_t elements) {
  static std::map<std::size_t, BenchProblem> cache;
  auto it = cache.find(elements);
  if (it == cache.end()) it = cache.emplace(elements, make_bench_problem(elements, 1)).first;
  return it->second;
}

std::size_t elements_arg(const benchmark::State& state) { return static_cast<std::size_t>(state.range(0)); }

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
}
void sizes_threads(benchmark::internal::Benchmark* b) {
  for (long n : {10000L, 100000L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

// The bond law alone, on inputs gathered into arrays of structs: no indexing of the element arrays.
void BM_ParallelBondKernel(benchmark::State& state) {
  const System& s = problem(elements_arg(state)).system;
  const Bonds& B = s.bonds;
  std::vector<ParallelBondParams> params(B.size());
  std::vector<ParallelBondState> hist(B.size());
  std::vector<ParallelBondInput> in(B.size());
  std::vector<ParallelBondOutput> out(B.size());
  for (std::uint32_t b = 0; b < B.size(); ++b) {
    params[b] = {B.kn[b], B.ks[b], bond_radius(s, b), 1.0, 1.0};
    hist[b] = {B.rest_length[b], bond_normal_force(s, b), B.fs[b], B.mt[b], B.mb[b], B.slip[b]};
    // A small stretch and rotation increment, so every spring is loaded.
    in[b].branch = bond_branch(s, b) * (1.0 + 1e-6);
    in[b].branch_prev = B.branch_prev[b];
    in[b].dtheta_i = Vec3(1e-7, -2e-7, 3e-7);
    in[b].dtheta_j = Vec3(-2e-7, 1e-7, 2e-7);
    in[b].radius_i = s.elements.radius[B.i[b]];
    in[b].radius_j = s.elements.radius[B.j[b]];
  }
  for (auto _ : state) {
    for (std::size_t b = 0; b < B.size(); ++b) out[b] = evaluate_parallel_bond(params[b], hist[b], in[b]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * B.size()));
  state.counters["bonds"] = static_cast<double>(B.size());
}
BENCHMARK(BM_ParallelBondKernel)->Apply(sizes);

void BM_EvaluateBonds(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  System s = problem(elements_arg(state)).system;
  for (auto _ : state) {
    backend::evaluate_bonds(s);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.bonds.size()));
}
BENCHMARK(BM_EvaluateBonds)->Apply(sizes_threads);

void BM_GatherForces(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  System s = problem(elements_arg(state)).system;
  for (auto _ : state) {
    backend::gather_forces(s);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.elements.size()));
}
BENCHMARK(BM_GatherForces)->Apply(sizes_threads);

void BM_DampForces(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  System s = problem(elements_arg(state)).system;
  // α = 0: the loop does the same work, and the forces it damps in place stay the same from iteration
  // to iteration instead of shrinking into denormals.
  s.model.damping.local = 0;
  for (auto _ : state) {
    backend::damp_forces(s);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.elements.size()));
}
BENCHMARK(BM_DampForces)->Apply(sizes_threads);

// Integrator stages of one step: the half kick with the drift, and the damping with the second half kick.
void BM_IntegratorStages(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  System s = problem(elements_arg(state)).system;
  s.dt = 0;  // with α = 0 (BM_DampForces), the loops run in full and the state stays the same
  s.model.damping.local = 0;
  for (auto _ : state) {
    backend::half_kick_and_drift(s);
    backend::damp_and_half_kick(s);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.elements.size()));
}
BENCHMARK(BM_IntegratorStages)->Apply(sizes_threads);

void BM_CollectBondEvents(benchmark::State& state) {
  System s = problem(elements_arg(state)).system;
  for (auto _ : state) {
    backend::collect_bond_events(s);
    benchmark::DoNotOptimize(s.bond_events.flagged.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.bonds.size()));
}
BENCHMARK(BM_CollectBondEvents)->Apply(sizes);

// Neighbour search and bond creation (with adjacency), as at assembly and after rewiring.
void BM_CreateBondNetwork(benchmark::State& state) {
  System s = problem(elements_arg(state)).system;
  for (auto _ : state) {
    create_bond_network(s);
    benchmark::DoNotOptimize(s.bonds.i.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * s.elements.size()));
  state.counters["bonds"] = static_cast<double>(s.bonds.size());
}
BENCHMARK(BM_CreateBondNetwork)->Apply(sizes);

// Twelve FCC neighbour vectors per element, reference and deformed by a small per-element affine
// strain plus noise: the many-body and strain kernels see realistic, non-degenerate inputs.
struct Neighbourhoods {
  static constexpr int kCount = 12;
  std::vector<Vec3> X, x;
};
Neighbourhoods neighbourhoods(std::size_t elements) {
  Neighbourhoods h;
  h.X.resize(elements * Neighbourhoods::kCount);
  h.x.resize(h.X.size());
  std::array<Vec3, 12> fcc;
  int k = 0;
  for (int a = 0; a < 3; ++a)
    for (int sa : {-1, 1})
      for (int sb : {-1, 1}) {
        Vec3 v = Vec3::Zero();
        v[a] = sa;
        v[(a + 1) % 3] = sb;
        fcc[static_cast<std::size_t>(k++)] = v * (2e-4 / std::sqrt(2.0));
      }
  std::uint64_t rng = 7;
  for (std::size_t e = 0; e < elements; ++e) {
    Mat3 F = Mat3::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) F(r, c) += 1e-3 * (uniform01(rng) - 0.5);
    for (int n = 0; n < Neighbourhoods::kCount; ++n) {
      const std::size_t q = e * Neighbourhoods::kCount + static_cast<std::size_t>(n);
      h.X[q] = fcc[static_cast<std::size_t>(n)];
      h.x[q] = F * h.X[q] + Vec3(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5) * 1e-9;
    }
  }
  return h;
}

void BM_ManyBodyEnergyForces(benchmark::State& state) {
  const std::size_t n = elements_arg(state);
  const Neighbourhoods h = neighbourhoods(n);
  constexpr int m = Neighbourhoods::kCount;
  std::vector<ManyBodyPrecompute> pre(n);
  for (std::size_t e = 0; e < n; ++e) pre[e] = manybody_precompute(&h.X[e * m], m);
  const Mat6 dC = volumetric_dC(50e9);
  const double omega = 4.0 / 3.0 * M_PI * 1e-12 / 0.64;
  std::vector<Vec3> f(n * m);
  double energy = 0;
  for (auto _ : state) {
    for (std::size_t e = 0; e < n; ++e)
      energy += manybody_energy_forces(&h.X[e * m], &h.x[e * m], m, pre[e], omega, dC, &f[e * m]);
    benchmark::DoNotOptimize(energy);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ManyBodyEnergyForces)->Apply(sizes);

void BM_LocalStrain(benchmark::State& state) {
  const std::size_t n = elements_arg(state);
  const Neighbourhoods h = neighbourhoods(n);
  constexpr int m = Neighbourhoods::kCount;
  double sum = 0;
  for (auto _ : state) {
    for (std::size_t e = 0; e < n; ++e) sum += local_strain(&h.X[e * m], &h.x[e * m], m).shear_von_mises;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_LocalStrain)->Apply(sizes);

// The whole step of the run loop (grips, then dynamics/step.cpp) on the standard problem:
// items_per_second is particle-steps/s, the figure `demcp bench` reports.
void BM_StandardStep(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  BenchProblem p = problem(elements_arg(state));
  for (auto _ : state) {
    drive_grips(p.system, p.rig);
    step(p.system, false);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.system.elements.size()));
}
BENCHMARK(BM_StandardStep)
    ->ArgsProduct({{10000, 50000, 100000}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace demcp
