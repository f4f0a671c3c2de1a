// SPDX-License-Identifier: MIT
// Restart files: everything a run needs to continue bit-for-bit, as one binary,
// little-endian, versioned file with a CRC-32 over its content, written atomically (atomic_file.hpp).
//
// Format version 3, in file order (u8/u16/u32/u64/i8/i32 little-endian integers, f64 IEEE 754):
//   "DEMCPCKP"                       8 bytes magic
//   version                          u32 (= 3)
//   header                           u64 n (elements), m (bonds), n_loading_state, n_loading_ids,
//                                    n_run_state (bytes of run_state_json); f64 dt, time; u64 step;
//                                    u64 broken_tension, broken_shear, reformed, failed_permanently,
//                                    created; u64 config_hash, rng_state; u8 periodic; f64 H[9]
//                                    (column-major)                              = 193 bytes
//   31 sections, in the order of the table in checkpoint.cpp, each:
//                                    4-char tag, u32 element size, u64 count, count × size raw bytes
//       elements (count n):  x x_ref v omega force torque (3 f64), radius inv_mass inv_inertia (f64),
//                            grain (i32), motion (u8)                    = 173 bytes per element
//       bonds (count m):     i j (u32), image (3 i8), gap0 kn ks tensile_strength shear_strength
//                            rest_length (f64), ref_branch branch_prev fs (3 f64), mt (f64),
//                            mb slip (3 f64), times_reformed (u16), state (u8)
//                                                                        = 190 bytes per bond
//                            (version 2 lacked ref_branch; version 1 also stored the bond radius and
//                            normal force, which follow from the rest: core/bonds.hpp)
//       loading_state (f64), loading_ids (u32), run_state_json (u8)
//   CRC-32 (IEEE 802.3)              u32 of every byte before it
// Fixed overhead: 12 + 193 + 31 × 16 + 4 = 705 bytes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "demcp/core/state.hpp"

namespace demcp {

inline constexpr std::uint32_t checkpoint_format_version = 3;


// What a restart needs, as plain data: the run's State (the System's base) and what the run adds. Of
// `bonds`, the per-step outputs force_j, torque_i and failing are not stored (the next force evaluation
// recomputes them): read_checkpoint sizes them to m, zeroed; write_checkpoint ignores them.
struct CheckpointData : State {
  std::uint64_t config_hash = 0;
  std::uint64_t rng_state = 0;
  // The loading machine's state, laid out by the caller (grip and marker element lists, peak stress...):
  // stored as given, not checked.
  std::vector<double> loading_state;
  std::vector<std::uint32_t> loading_ids;
  std::string run_state_json;  // free-form, stored as bytes
};

// Writes `data` to `path` atomically (temp + fsync + rename). Throws std::invalid_argument if `data`
// is not a state read_checkpoint would accept (array lengths, endpoints, enums, non-finite values),
// std::runtime_error naming the path if writing fails; `path` is then untouched.
void write_checkpoint(const std::filesystem::path& path, const CheckpointData& data);

// Reads and validates a checkpoint: magic, format version, every section's tag, element size and
// count against the header, the file size, the CRC-32, then the content (bond endpoints < n, enum
// values in range, finite doubles, positive radii). Any problem throws InputError
// "checkpoint '<path>': <what is wrong>". Never allocates more than the file's size implies.
CheckpointData read_checkpoint(const std::filesystem::path& path);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320) continuing from `crc` (0 to start): detects
// every error confined to 32 consecutive bits, so any single corrupted byte.
std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc = 0);

// Numbered checkpoints in one folder, checkpoint_<step, 12+ digits>.bin, keeping the newest `keep`.
// Ordering is by step number. Other files, including the temporaries of a killed write
// (checkpoint_...bin.tmp.<pid>), are neither listed nor deleted.
class CheckpointRotation {
 public:
  // Creates `directory` if needed. Throws std::invalid_argument if keep is 0.
  CheckpointRotation(std::filesystem::path directory, std::size_t keep);

  // Writes checkpoint_<step>.bin, then deletes all but the `keep` highest-step checkpoints.
  // Returns the path written.
  std::filesystem::path write(std::uint64_t step, const CheckpointData& data);

  // The highest-step checkpoint, if any.
  std::optional<std::filesystem::path> latest() const;

  // All checkpoints, lowest step first (a resume falls back along this list if the latest is bad).
  std::vector<std::filesystem::path> list() const;

  // "checkpoint_000000001234.bin".
  static std::string file_name(std::uint64_t step);

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  std::size_t keep_;
};

}  // namespace demcp
