// SPDX-License-Identifier: MIT
#include "demcp/backend/threads.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demcp::threads {

int choose_thread_count(int requested, std::size_t elements, int available) {
  if (requested > 0) return requested;
  available = std::max(available, 1);
  if (elements == 0) return available;
  const std::size_t earned = std::max<std::size_t>(elements / elements_per_thread, 1);
  return static_cast<int>(std::min(static_cast<std::size_t>(available), earned));
}

int configure_threads(int requested, std::size_t elements) {
#ifdef _OPENMP
  // The runtime's default before any call here changed it.
  static const int available = omp_get_max_threads();
  const int n = choose_thread_count(requested, elements, available);
  omp_set_num_threads(n);
  return n;
#else
  (void)requested;
  (void)elements;
  return 1;
#endif
}

int current_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void make_idle_threads_passive(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (::setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
#if defined(_OPENMP) && !defined(__clang__)
  // libgomp has read its environment already; LLVM's runtime reads it at the first parallel region.
  ::execv("/proc/self/exe", argv);  // returns only if it failed: go on with the runtime's default
#else
  (void)argv;
#endif
}

}  // namespace demcp::threads
