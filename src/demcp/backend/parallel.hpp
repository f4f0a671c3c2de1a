// SPDX-License-Identifier: MIT
// The CPU back-end's loops for work outside the time step (the probe's strain components, the output
// fields): OpenMP stays in backend/. Each index must write only what belongs to it, so the bits do
// not depend on the thread count.
#pragma once
#include <cstddef>

namespace demcp::backend {

// body(i) for every i in [0, n), spread evenly over the threads.
template <class Body>
void for_each_index(std::ptrdiff_t n, const Body& body) {
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) body(i);
}

// body(i) for every i in [0, n), a few independent tasks of uneven cost: each thread takes the next
// task when done; all in turn on the calling thread when `parallel` is false (large tasks that run
// their own parallel loops). Only the pragma reads `parallel`: unused in the serial build.
template <class Body>
void for_each_task(int n, const Body& body, [[maybe_unused]] bool parallel) {
#pragma omp parallel for schedule(dynamic) if (parallel)
  for (int i = 0; i < n; ++i) body(i);
}

}  // namespace demcp::backend
