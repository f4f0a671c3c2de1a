// SPDX-License-Identifier: MIT
// Reads back the VTU files that write_vtu produces (vtu_writer.hpp), so frames of a run can be analysed
// after the fact (`demcp fields`). Only that layout is accepted: binary, raw appended data,
// header_type UInt64, little endian, the n_points vertex cells first and then the lines.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace demcp {

struct VtuData {
  std::size_t n_points = 0;
  std::size_t n_lines = 0;
  std::vector<double> xyz;                 // 3 per point
  std::vector<std::int64_t> lines;         // 2 per line: the points it joins
  // Arrays by name, `components` values per point (point_*) or per line (cell_*: the vertex cells'
  // padding is dropped, so index b is line b).
  struct Array {
    int components = 1;
    std::vector<double> values;  // Float64 arrays; Int32 ones converted exactly
  };
  std::map<std::string, Array> point_fields, cell_fields;
};

// Throws InputError naming the path (missing file, not a VTU of this writer, truncated data,
// connectivity that is not vertices-then-lines).
VtuData read_vtu(const std::filesystem::path& path);

}  // namespace demcp
