// SPDX-License-Identifier: MIT
// The memory a configuration needs, estimated before anything is allocated, against the memory the
// machine has: a request beyond it is bad input (exit 2, with both figures), not a std::bad_alloc
// after minutes of packing, nor a machine driven into swap.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "demcp/config/config.hpp"
#include "demcp/packing/specimen.hpp"

namespace demcp {

// Bytes the System holds per element and per bond (sizeof of every per-item array of Elements, Bonds,
// the bond adjacency and the hardening walks' stamps); with the many-body term, its per-item arrays too.
std::size_t bytes_per_element(bool manybody);
std::size_t bytes_per_bond(bool manybody);

// Bonds per element of each packing at bonding gap g_b (bonds.gap_tolerance): lattices by their
// neighbour shells within the gap; a random packing (and a file) by interpolating the coordinations
// measured on a periodic cell of 485 elements at the default radii, 2.7, 3.9, 4.66 and 5.72 bonds per
// element at g_b = 0, 0.1, 0.3 and 0.6 (`demcp elastic --set specimen.size=[3e-3,3e-3,3e-3] --set
// bonds.gap_tolerance=g_b`: bonds over elements of stiffness.json), beyond 0.6 as the shell volume.
double bonds_per_element(const std::string& packing_type, double gap_tolerance);

struct MemoryEstimate {
  double packing_elements = 0;  // spheres of the packing before the specimen is carved from it
  double elements = 0;          // elements of the specimen
  double bonds = 0;
  double bytes = 0;             // the larger of the packing stage and the assembled System
};

// From the keys alone (packing.*, specimen.*, bonds.gap_tolerance, bonds.rewiring, manybody.type);
// a packing file is counted once read (`file_elements`), before its bonds are made.
MemoryEstimate estimate_memory(const Config& config, const SpecimenGeometry& geometry,
                               double file_elements = 0);

// The same from the counts: spheres packed, elements kept, bonds per element; the many-body term's
// arrays and rewiring's reserve (a quarter more bond capacity) when on.
MemoryEstimate estimate_memory(double packing_elements, double elements, double bonds_per_element, bool manybody,
                               bool rewiring);

// What this process may still allocate: the least of MemAvailable (/proc/meminfo), the cgroup's
// memory.max less its anonymous memory (memory.stat; page cache is reclaimed), and RLIMIT_AS less the
// process's VmSize; none if none is known. `root` prefixes those paths (a test's fake /proc and /sys).
std::optional<double> available_memory_bytes(const std::string& root = "");

// Throws InputError when `estimate` exceeds `available`, naming both (GiB) and the keys that set the
// size; `what` says which keys (e.g. "specimen.size with packing.radius_min/radius_max").
void require_memory(const MemoryEstimate& estimate, std::optional<double> available, const std::string& what);

// The periodic box a random packing is made in: the cell itself, or an open specimen's bounding box
// with 2 R_max on each side, at least 6 R_max along each edge (three of the packing's pair-search cutoffs).
Vec3 random_packing_box(const SpecimenGeometry& geometry, double r_max);

// Smallest edge of a periodic cell the pair searches work on: three of their cutoffs (the bonding
// cutoff 2 R_max (1 + g_b/2) and, with contact on, 2 R_max + 0.2 R_min), so that each pair is met once.
double min_periodic_edge(const Config& config);

}  // namespace demcp
