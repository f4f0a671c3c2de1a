// SPDX-License-Identifier: MIT
// What a checkpoint costs on the default dog-bone (examples/default.yaml, about 17 900 elements and
// 62 900 bonds): one time step of the run loop, against one checkpoint (the copy of the state into
// CheckpointData, serialisation, CRC and the atomic write with fsync). docs/performance.md.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "demcp/dynamics/step.hpp"
#include "demcp/loading/tensile.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/tensile_run.hpp"

namespace demcp {
namespace {

// The default specimen with its grips, as `demcp run` sets it up (once per process).
struct DefaultRun {
  System system;
  TensileRig rig;
};
const DefaultRun& default_run() {
  static const DefaultRun run = [] {
    const Config c = default_config({});
    Assembly a = build_assembly(c);
    DefaultRun r{std::move(a.system), {}};
    const double ramp = 3.0 * a.geometry.total_length() / std::sqrt(r.system.model.bond.modulus / r.system.model.density);
    r.rig = setup_tensile(r.system, a.geometry, c.get_real("loading.velocity"), 0.5 * a.geometry.grip_length, ramp);
    evaluate_forces(r.system, true);
    return r;
  }();
  return run;
}

void BM_DefaultDogboneStep(benchmark::State& state) {
  DefaultRun r = default_run();
  for (auto _ : state) {
    drive_grips(r.system, r.rig);
    step(r.system, false);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r.system.elements.size()));
  state.counters["elements"] = static_cast<double>(r.system.elements.size());
}
BENCHMARK(BM_DefaultDogboneStep)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DefaultDogboneCheckpoint(benchmark::State& state) {
  const System& s = default_run().system;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("demcp_bench_checkpoint_" + std::to_string(getpid()) + ".bin");
  for (auto _ : state) write_checkpoint(path, checkpoint_of(s));
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
  state.counters["file_bytes"] = bytes;
  state.counters["bytes_per_element"] = bytes / static_cast<double>(s.elements.size());
  state.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * bytes));
}
BENCHMARK(BM_DefaultDogboneCheckpoint)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace demcp
