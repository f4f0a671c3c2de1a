// SPDX-License-Identifier: MIT
// demcp's idle OpenMP threads sleep rather than spin (backend/threads.hpp), so a second thread costs
// CPU time only for its share of the work and the synchronisation: the CPU time of a two-thread run
// stays close to that of a one-thread run. A spinning thread would burn CPU through every serial
// stretch of the step (here most of it: at 1 500 elements only the bond loop runs in parallel).
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdlib>
#include <string>

#include "../support/cli.hpp"

namespace {

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double bench_cpu_seconds(int threads) {
  const double before = children_cpu_seconds();
  const auto r = demcp::test::run_demcp("bench --elements 1500 --steps 1500 --threads " + std::to_string(threads));
  EXPECT_EQ(r.code, 0) << r.output;
  return children_cpu_seconds() - before;
}

TEST(Threads, SecondThreadWaitsAsleep) {
  // demcp's own default, not the environment's.
  unsetenv("OMP_WAIT_POLICY");
  unsetenv("GOMP_SPINCOUNT");
  const double one = bench_cpu_seconds(1);
  const double two = bench_cpu_seconds(2);
  // Measured on a loaded 2-vCPU VM: two/one = 0.97-1.08 with sleeping threads, 2-7 with libgomp's
  // default spinning.
  EXPECT_LT(two, 1.25 * one) << "CPU time: " << one << " s on 1 thread, " << two << " s on 2";
}

}  // namespace
