// SPDX-License-Identifier: MIT
// Counter-based random numbers: a value depends only on (seed, stream, index, k), never on call
// order or thread count, so grains and orientations are the same at any parallel layout.
#pragma once
#include <cstdint>

namespace demcp::crystal_detail {

// splitmix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Streams keep different uses of one user seed independent.
enum class Stream : std::uint64_t { orientation = 1, grain_seed = 2 };

// Uniform double in [0, 1) from the top 53 bits of the hash of (seed, stream, index, k).
constexpr double uniform01(std::uint64_t seed, Stream stream, std::uint64_t index, std::uint64_t k) {
  std::uint64_t h = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(stream)));
  h = splitmix64(h ^ index);
  h = splitmix64(h ^ k);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace demcp::crystal_detail
