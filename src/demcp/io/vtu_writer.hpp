// SPDX-License-Identifier: MIT
// ParaView output: one VTK XML UnstructuredGrid (.vtu) per frame, elements as
// VTK_VERTEX cells and bonds as VTK_LINE cells in the same file, plus a .pvd collection that lists
// the frames with their times. Independent of the engine's stores: it takes plain arrays.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace demcp {

// One data array: `components` values per point (or per line), interleaved, e.g. x0 y0 z0 x1 ...
struct VtuField {
  std::string name;
  int components;
  const double* data;
};

struct VtuIntField {
  std::string name;
  int components;
  const std::int32_t* data;
};

// VTK cell type ids (VTK file formats, "Cell types").
inline constexpr std::uint8_t vtk_vertex = 1;
inline constexpr std::uint8_t vtk_line = 3;

// Writes `path` atomically as a binary VTU: header_type="UInt64", little endian, all arrays in one
// raw <AppendedData> block (each array: a UInt64 byte count, then the bytes).
// - xyz: 3 * n_points coordinates; point fields: n_points * components values each.
// - Cells: cell k < n_points is the vertex of point k; cell n_points + b is line b, joining points
//   line_connectivity[2b] and line_connectivity[2b + 1] (indices into the points).
// - Cell fields are given for the lines only (n_lines * components values); the writer pads them with
//   zeros for the n_points vertex cells, so every cell array covers all n_points + n_lines cells.
// Throws std::invalid_argument for a missing data pointer, components < 1 or a line index out of
// range, and std::runtime_error naming the path if the file cannot be written.
void write_vtu(const std::filesystem::path& path, std::size_t n_points, const double* xyz,
               const std::vector<VtuField>& point_fields, const std::vector<VtuIntField>& point_int_fields,
               std::size_t n_lines, const std::int64_t* line_connectivity,
               const std::vector<VtuField>& cell_fields, const std::vector<VtuIntField>& cell_int_fields);

struct PvdEntry {
  std::int64_t step;
  double time_s;
  std::string file;  // relative to the .pvd's folder, e.g. "frames/frame_000123.vtu"
};

// The .pvd collection of a frame series. It is rewritten atomically after every frame, so it is
// always a complete, valid file that ParaView can open while the run goes on.
class PvdSeries {
 public:
  // Starts an empty series at pvd_path (creating the frames/ folder beside it) and writes it.
  explicit PvdSeries(std::filesystem::path pvd_path);

  // Restart: reads the series that an earlier run of this writer left at pvd_path, keeps the
  // entries with step <= keep_up_to_step and rewrites the file. A missing file gives an empty series.
  // The frame files of the dropped entries are left on disk (they are rewritten when the run gets
  // there again). Throws std::runtime_error naming the path for a file this writer did not produce.
  static PvdSeries reopen(std::filesystem::path pvd_path, std::int64_t keep_up_to_step);

  // Where the frame of `step` goes: <pvd folder>/frames/frame_<step, 6+ digits>.vtu.
  std::filesystem::path frame_path(std::int64_t step) const;

  // Adds the frame of `step` (already written at frame_path(step)) and rewrites the .pvd. Steps must
  // increase; the same step as the last entry replaces it. Throws std::invalid_argument otherwise.
  void append(std::int64_t step, double time_s);

  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  PvdSeries(std::filesystem::path pvd_path, std::vector<PvdEntry> entries);
  void write() const;

  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

// "frames/frame_000123.vtu": the frame file of `step` relative to the .pvd's folder.
std::string pvd_frame_relative_path(std::int64_t step);

}  // namespace demcp
