// SPDX-License-Identifier: MIT
#include "demcp/backend/threads.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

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

int idle_cores(std::string_view loadavg, int cores) {
  // "0.52 0.58 0.59 3/467 12345": the 1-minute load average, then the runnable tasks now (this one
  // included). Both must say a core is busy: the count alone catches programs that run for an
  // instant (a shell, a compiler's start), the average alone programs that have just stopped.
  double average = 0;
  const char* const text_end = loadavg.data() + loadavg.size();
  const auto [average_end, average_error] = std::from_chars(loadavg.data(), text_end, average);
  if (average_error != std::errc()) return cores;
  std::size_t field = 0;
  for (int k = 0; k < 3 && field != std::string_view::npos; ++k) field = loadavg.find(' ', field + 1);
  if (field == std::string_view::npos) return cores;
  const char* begin = loadavg.data() + field + 1;
  int runnable = 0;
  const auto [end, error] = std::from_chars(begin, text_end, runnable);
  if (error != std::errc() || end == begin || *end != '/') return cores;
  const int busy = std::min(std::max(runnable - 1, 0), static_cast<int>(average + 0.5));
  return std::clamp(cores - busy, 1, std::max(cores, 1));
}

int configure_threads(int requested, std::size_t elements) {
#ifdef _OPENMP
  // The runtime's default before any call here changed it, less the cores other programs use now
  // (unless OMP_NUM_THREADS chose the count).
  static const int available = [] {
    if (std::getenv("OMP_NUM_THREADS") != nullptr) return omp_get_max_threads();
    std::ifstream in("/proc/loadavg");
    const std::string loadavg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return idle_cores(loadavg, omp_get_max_threads());
  }();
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
