// SPDX-License-Identifier: MIT
// The machine's limits, for the roofline in docs/performance.md: a STREAM triad (McCalpin) for the
// memory bandwidth on 1 and 2 threads, and a chain of independent multiply-adds for the FLOP/s peak,
// as compiled by default (SSE2, no FMA) and with AVX2+FMA and AVX-512 code paths the CPU offers;
// and what one parallel loop costs beyond its work, for the thread policy (backend/threads.hpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

// a = b + s c over arrays far larger than the caches (3 × 128 MiB). bytes_per_second counts
// 24 B per index as STREAM does; the write-allocate of a adds a hidden 8 B on x86.
void BM_StreamTriad(benchmark::State& state) {
  const auto threads = static_cast<int>(state.range(0));
  const std::ptrdiff_t n = std::ptrdiff_t{1} << 24;
  std::vector<double> a(static_cast<std::size_t>(n)), b(a.size()), c(a.size());
  // First touch by the threads that use the pages.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    a[k] = 0.0;
    b[k] = 1.0;
    c[k] = 2.0;
  }
  const double scalar = 3.0;
  for (auto _ : state) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      a[k] = b[k] + scalar * c[k];
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * n * 3 * static_cast<std::int64_t>(sizeof(double)));
}
BENCHMARK(BM_StreamTriad)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// 64 independent accumulators = 8 AVX-512 chains: enough to cover two FMA pipes of 4-cycle latency.
constexpr int kLanes = 64;
constexpr long kRounds = 1 << 19;

double madd_default(double m, double c) {
  double acc[kLanes];
  for (int k = 0; k < kLanes; ++k) acc[k] = k;
  for (long r = 0; r < kRounds; ++r)
    for (int k = 0; k < kLanes; ++k) acc[k] = acc[k] * m + c;
  double s = 0;
  for (double v : acc) s += v;
  return s;
}

__attribute__((target("avx2,fma"))) double madd_avx2(double m, double c) {
  double acc[kLanes];
  for (int k = 0; k < kLanes; ++k) acc[k] = k;
  for (long r = 0; r < kRounds; ++r)
    for (int k = 0; k < kLanes; ++k) acc[k] = std::fma(acc[k], m, c);
  double s = 0;
  for (double v : acc) s += v;
  return s;
}

__attribute__((target("avx512f"))) double madd_avx512(double m, double c) {
  double acc[kLanes];
  for (int k = 0; k < kLanes; ++k) acc[k] = k;
  for (long r = 0; r < kRounds; ++r)
    for (int k = 0; k < kLanes; ++k) acc[k] = std::fma(acc[k], m, c);
  double s = 0;
  for (double v : acc) s += v;
  return s;
}

// One multiply-add per accumulator per round = 2 FLOP; each thread runs its own chains.
template <double (*Kernel)(double, double)>
void BM_PeakFlops(benchmark::State& state) {
  const auto threads = static_cast<int>(state.range(0));
  double sink = 0;
  for (auto _ : state) {
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    sink += Kernel(0.999999, 1e-9);
    benchmark::DoNotOptimize(sink);
  }
  state.counters["FLOP/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * threads * kLanes * kRounds * 2.0,
                                                benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_PeakFlops, madd_default)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime();
BENCHMARK_TEMPLATE(BM_PeakFlops, madd_avx2)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime();
BENCHMARK_TEMPLATE(BM_PeakFlops, madd_avx512)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime();

// One parallel loop of the back-end's smallest parallel size (4 096 doubles, a multiply each): its
// time on 2 threads less that on 1 is the fork, wake-up and closing barrier. Run it with
// OMP_WAIT_POLICY=passive for demcp's wait policy (this executable does not set it) or active.
void BM_ParallelRegion(benchmark::State& state) {
  const auto threads = static_cast<int>(state.range(0));
  std::vector<double> a(4096, 1.0);
  for (auto _ : state) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < a.size(); ++i) a[i] *= 1.0000001;
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_ParallelRegion)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime();

}  // namespace
