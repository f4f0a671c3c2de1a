// SPDX-License-Identifier: MIT
// Thread policy of the CPU back-end: how many OpenMP threads a run uses, and how idle ones wait.
// The only place outside the loops themselves that talks to the OpenMP runtime. The policy changes
// speed only: every loop writes by its own index, so the bits do not depend on the thread count.
#pragma once
#include <cstddef>
#include <string_view>

namespace demcp::threads {

// Elements each thread needs to earn its keep. A step costs about 0.5 µs per element on one thread
// (1.9 M particle-steps/s), and each of its parallel loops about 6 µs more on two threads with idle
// threads asleep (fork, wake-up, barrier: BM_ParallelRegion, 15.5 against 10.0 µs on the shared
// 2-vCPU VM at load 9; 1.27 ms with spinning threads). 1 000 elements per thread keeps half a step's
// work (0.5 ms at 2 000 elements) far above the synchronisation of its loops (at most 6 a step);
// below 2 000 elements most loops run serially under their own `if` clauses anyway.
// docs/performance.md, "Threads on a shared machine".
inline constexpr std::size_t elements_per_thread = 1000;

// The team size: `requested` when > 0; else elements / elements_per_thread, at least 1 and at most
// `available`; elements 0 means the size is not known yet (a run's set-up) and gives `available`.
int choose_thread_count(int requested, std::size_t elements, int available);

// Cores left to this program: `cores` less the cores that /proc/loadavg says other programs keep busy
// (the fewer of the other runnable tasks now, its fourth field less this program's own thread, and
// the rounded 1-minute load average), at least 1; `cores` when the text cannot be read. A parallel loop is as slow as its slowest thread, so a thread that must share its core
// with another program makes N threads slower than one (bench/contended.sh).
int idle_cores(std::string_view loadavg, int cores);

// Sets the OpenMP team size for the parallel loops that follow to choose_thread_count(requested,
// elements, available) and returns it; `available` is the runtime's default (OMP_NUM_THREADS or all
// cores), less the cores that other programs kept busy when the first call read /proc/loadavg
// (not when OMP_NUM_THREADS set the count).
int configure_threads(int requested, std::size_t elements = 0);

// The team size the next parallel loop gets (1 without OpenMP).
int current_threads();

// Makes idle OpenMP threads sleep instead of spinning, so that on a busy machine they do not take the
// core that the working thread needs. Sets OMP_WAIT_POLICY=passive unless the user set
// OMP_WAIT_POLICY or GOMP_SPINCOUNT; GCC's runtime reads them only as it loads, before main(), so
// there the program is executed again (execv of /proc/self/exe, same arguments, no shell) with the
// variable set. Call first thing in main(); returns when the policy is in force or cannot be set.
void make_idle_threads_passive(char** argv);

}  // namespace demcp::threads
