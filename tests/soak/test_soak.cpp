// SPDX-License-Identifier: MIT
// Soak: a tensile run of about 6 000 elements × 2 000 steps (1.2e7 element-steps) through the real run
// loop with every output on (CSV rows, VTU frames, checkpoints, the run checks), whose resident memory
// must not grow once each kind of output has been written a few times.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "demcp/simulation/tensile_run.hpp"

namespace fs = std::filesystem;

namespace demcp {
namespace {

// Resident set size from /proc/self/statm (second field, pages), read without allocating.
std::size_t resident_bytes() {
  char buf[128] = {};
  const int fd = open("/proc/self/statm", O_RDONLY);
  if (fd < 0) return 0;
  const ssize_t n = read(fd, buf, sizeof buf - 1);
  close(fd);
  if (n <= 0) return 0;
  char* end = nullptr;
  std::strtoull(buf, &end, 10);                         // total program size
  const unsigned long long pages = std::strtoull(end, nullptr, 10);  // resident
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

TEST(Soak, ResidentMemoryDoesNotGrowDuringALongRunWithOutputs) {
  const fs::path out = fs::temp_directory_path() / ("demcp_soak_" + std::to_string(getpid()));
  fs::remove_all(out);
  constexpr std::uint64_t every = 100, warm = 300, steps = 2000;
  const Config config = default_config({
      "specimen.shape=cylinder", "specimen.gauge_diameter=6e-3", "specimen.gauge_length=12e-3",
      "loading.velocity=0.5",  // slow enough to stay elastic for all 2 000 steps: no early stop
      "output.record_every=20", "output.vtk_every=" + std::to_string(every),
      "output.progress_every=" + std::to_string(every), "checkpoint.every=" + std::to_string(every),
      "output.plot=false", "loading.max_steps=" + std::to_string(steps)});
  std::vector<std::pair<std::uint64_t, std::size_t>> samples;
  samples.reserve(steps / every + 1);
  RunOptions opt;
  opt.out_dir = out;
  opt.quiet = true;
  opt.config_source = "soak test";
  opt.on_progress = [&samples](std::uint64_t step) { samples.emplace_back(step, resident_bytes()); };
  const RunOutcome r = run_tensile_test(config, opt);
  ASSERT_EQ(r.steps, steps);
  ASSERT_EQ(samples.size(), steps / every);
  ASSERT_GT(samples.front().second, 0u) << "no /proc/self/statm";
  std::size_t elements = 0;
  {
    const std::string summary = [&] {
      std::FILE* f = std::fopen((out / "summary.json").c_str(), "r");
      std::string text(1 << 16, '\0');
      text.resize(std::fread(text.data(), 1, text.size(), f));
      std::fclose(f);
      return text;
    }();
    elements = std::stoul(summary.substr(summary.find("\"n_elements\": ") + 14));
  }
  EXPECT_GE(static_cast<double>(elements) * static_cast<double>(steps), 1e6);

  // Baseline: after `warm` steps, when every output (row, frame, checkpoint, checks) has run three
  // times and the allocator holds the buffers they reuse.
  const auto base = std::find_if(samples.begin(), samples.end(), [&](const auto& p) { return p.first == warm; });
  ASSERT_NE(base, samples.end());
  std::size_t peak = base->second;
  for (auto it = base; it != samples.end(); ++it) peak = std::max(peak, it->second);
  const double growth = static_cast<double>(peak) - static_cast<double>(base->second);
  // What may legitimately grow: the curve kept for the metrics (2 doubles per row, 80 rows here) and
  // the PVD frame list (21 entries): under 8 KB. 256 KB is 64 pages of allocator slack; a leak of
  // 150 B per step or 16 KB per output (a tenth of one frame's element data) would exceed it.
  // Measured: 0 B (14.1 MB from step 100 to the end).
  EXPECT_LT(growth, 256.0 * 1024) << "RSS at step " << warm << ": " << base->second << " B, peak after: " << peak
                                  << " B";
  RecordProperty("rss_after_warmup_bytes", std::to_string(base->second));
  RecordProperty("rss_growth_bytes", std::to_string(static_cast<long long>(growth)));
  fs::remove_all(out);
}

}  // namespace
}  // namespace demcp
