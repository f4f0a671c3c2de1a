// SPDX-License-Identifier: MIT
// The memory estimate made from the keys before anything is allocated: its element and bond counts
// against assemblies built from the same keys, its bytes against the bytes the built System holds, and
// the refusal (InputError with the estimate and what is available) beyond the machine's memory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/bench.hpp"
#include "demcp/simulation/resources.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

struct Built {
  MemoryEstimate estimate;
  double elements, bonds, bytes;
};

Built build(const std::vector<std::string>& settings) {
  const Config c = default_config(settings);
  const Assembly a = build_assembly(c);
  return {estimate_memory(c, geometry_from_config(c)), static_cast<double>(a.system.elements.size()),
          static_cast<double>(a.system.bonds.size()), static_cast<double>(system_bytes(a.system))};
}

// A lattice is exact: fcc has 12 nearest neighbours (6 bonds per element) within g_b = 0.1, and 6 more
// at √2 times the distance once the gap 2(√2 − 1)R ≈ 0.83 R is allowed.
TEST(MemoryEstimate, LatticeCountsAreExact) {
  for (const char* gap : {"0.1", "0.9"}) {
    const Built b = build({"packing.type=fcc", "specimen.shape=periodic", "packing.lattice_cells=[4, 4, 4]",
                           std::string("bonds.gap_tolerance=") + gap});
    EXPECT_EQ(b.estimate.elements, 256.0);
    EXPECT_EQ(b.elements, 256.0);
    EXPECT_EQ(b.estimate.bonds, b.bonds) << gap;
  }
  EXPECT_EQ(bonds_per_element("fcc", 0.1), 6.0);
  EXPECT_EQ(bonds_per_element("fcc", 0.9), 9.0);
  EXPECT_EQ(bonds_per_element("bcc", 0.1), 4.0);
  EXPECT_EQ(bonds_per_element("sc", 0.1), 3.0);
}

// A random packing's count follows from porosity and the mean sphere volume; its coordination is the
// measured one. Open specimens lose bonds at the surface, so the estimate is an upper bound there.
TEST(MemoryEstimate, RandomPackingCountsAndBytesMatchTheAssembly) {
  const Built cell = build({"specimen.shape=periodic", "specimen.size=[3e-3, 3e-3, 3e-3]"});
  EXPECT_NEAR(cell.estimate.elements / cell.elements, 1.0, 0.02);
  EXPECT_NEAR(cell.estimate.bonds / cell.bonds, 1.0, 0.05);
  const Built cylinder =
      build({"specimen.shape=cylinder", "specimen.gauge_diameter=2.5e-3", "specimen.gauge_length=5e-3"});
  EXPECT_NEAR(cylinder.estimate.elements / cylinder.elements, 1.0, 0.1);
  // Six element diameters across, about half the elements lie at the surface with fewer bonds.
  EXPECT_GE(cylinder.estimate.bonds, cylinder.bonds);
  EXPECT_LE(cylinder.estimate.bonds, 1.5 * cylinder.bonds);
  // Bytes per item from the structs: the System's arrays hold them for the built counts, but for the
  // hardening walks' stamps (4 bytes per element and per bond), allocated at the first bond event.
  const double stores = cell.elements * static_cast<double>(bytes_per_element(false)) +
                        cell.bonds * static_cast<double>(bytes_per_bond(false));
  EXPECT_LE(stores, cell.bytes + 4.0 * (cell.elements + cell.bonds));
  EXPECT_GE(stores, 0.95 * cell.bytes);
  // The estimate of the peak (stores plus the bond candidates) lies above what stays allocated.
  EXPECT_GE(cell.estimate.bytes, 0.95 * cell.bytes);
  EXPECT_LE(cell.estimate.bytes, 1.3 * cell.bytes);
}

TEST(MemoryEstimate, DogboneVolumeIsIntegratedNotBoxed) {
  // The default dog-bone: about 17 900 elements (README); its bounding box would hold twice as many.
  const Config c = default_config({});
  const MemoryEstimate m = estimate_memory(c, geometry_from_config(c));
  EXPECT_NEAR(m.elements, 17900, 0.1 * 17900);
  EXPECT_GT(m.packing_elements, 2 * m.elements);
}

TEST(MemoryEstimate, RefusedBeyondWhatIsAvailableWithBothFigures) {
  // 1 m³ of 0.2 mm spheres: 1.8e10 elements, some 19 000 GiB.
  const Config c = default_config({"specimen.shape=box", "specimen.size=[1, 1, 1]"});
  const MemoryEstimate m = estimate_memory(c, geometry_from_config(c));
  EXPECT_GT(m.elements, 1e10);
  try {
    require_memory(m, 64.0 * (1 << 30), "keys 'specimen.*'");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("keys 'specimen.*'"), std::string::npos) << what;
    EXPECT_NE(what.find(fmt::format("{:.3g} GiB", m.bytes / (1 << 30))), std::string::npos) << what;
    EXPECT_NE(what.find("64 GiB of memory is available"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(require_memory(m, 2 * m.bytes, "x"));
  EXPECT_NO_THROW(require_memory(m, std::nullopt, "x"));  // nothing known: nothing refused
  // The machine's figure: positive on Linux (MemAvailable at least).
  const auto available = available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 0.0);
  EXPECT_THROW(build_assembly(c), InputError);  // refused before the packing is made
}

// The cgroup's limit counts its anonymous memory, not its page cache (reclaimed before the kernel kills).
TEST(MemoryEstimate, AvailableIsTheLeastOfMemAvailableAndTheCgroupsRoom) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("demcp_test_resources_" + std::to_string(::getpid()));
  std::filesystem::create_directories(root / "proc");
  std::filesystem::create_directories(root / "sys/fs/cgroup");
  constexpr double gib = 1024.0 * 1024.0 * 1024.0;
  std::ofstream(root / "proc/meminfo") << "MemTotal:       16777216 kB\nMemAvailable:    8388608 kB\n";
  EXPECT_EQ(available_memory_bytes(root.string()), 8 * gib);  // no cgroup limit
  std::ofstream(root / "sys/fs/cgroup/memory.max") << 4 * static_cast<long long>(gib) << "\n";
  std::ofstream(root / "sys/fs/cgroup/memory.current") << static_cast<long long>(3.5 * gib) << "\n";
  std::ofstream(root / "sys/fs/cgroup/memory.stat") << "anon " << static_cast<long long>(gib) << "\nfile "
                                                     << static_cast<long long>(2.5 * gib) << "\n";
  EXPECT_EQ(available_memory_bytes(root.string()), 3 * gib);
  std::ofstream(root / "sys/fs/cgroup/memory.max") << "max\n";
  EXPECT_EQ(available_memory_bytes(root.string()), 8 * gib);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace demcp
