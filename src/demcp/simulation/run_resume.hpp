// SPDX-License-Identifier: MIT
// What a resume needs to continue a run exactly and to know that a folder's files belong together:
// which records and frames a stop at any step leaves for the resume to keep, the digest of the CSV
// rows a checkpoint was written after, and the curve read back from them.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "demcp/simulation/stress_strain_record.hpp"

namespace demcp {

// The last step whose output a resume keeps, of outputs written every `every` steps (0: only at step 0):
// `step` itself when it is on that schedule, else step - 1. A run that stops off the schedule writes
// one extra row or frame at its last step; an uninterrupted run has none there, so the resume drops it.
std::uint64_t kept_output_step(std::uint64_t step, std::int64_t every);

// FNV-1a (64 bit) over the bit patterns of the values of the rows, in order; every NaN counts as the
// same value. The run adds each scheduled CSV row; a resume recomputes it from the file (%.17g reads
// back to the same doubles), so a CSV of another run, or with rows missing or changed, shows.
class RowDigest {
 public:
  void add(std::span<const double> row);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

// Deletes the frame files frames_dir/frame_<step>.vtu of steps after `step` (a killed or stopped
// run's last frames; the resumed run writes those it reaches again). Other files are left alone.
void remove_frames_after(const std::filesystem::path& frames_dir, std::uint64_t step);

struct CurveSoFar {
  std::vector<StressStrainRow> rows;  // the rows kept, in file order
  RowDigest digest;                   // over the rows kept
};

// Reads the rows of stress_strain.csv whose step is <= keep_up_to_step (a torn last line, without its
// newline, is dropped as truncate_csv_after_step does). Throws InputError naming the file if it cannot
// be read or a row does not have one number per column of stress_strain_columns.
CurveSoFar read_curve_so_far(const std::filesystem::path& csv, std::uint64_t keep_up_to_step);

}  // namespace demcp
