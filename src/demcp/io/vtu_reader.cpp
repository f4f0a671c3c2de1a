// SPDX-License-Identifier: MIT
#include "demcp/io/vtu_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "demcp/util/error.hpp"

namespace demcp {
namespace {

static_assert(std::endian::native == std::endian::little, "VTU reader assumes a little-endian host");

class Reader {
 public:
  explicit Reader(std::filesystem::path path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("'{}': {}", path_.string(), what));
  }

  std::optional<std::string> attribute(const std::string& tag, const std::string& name) const {
    const std::string key = " " + name + "=\"";
    const std::size_t begin = tag.find(key);
    if (begin == std::string::npos) return std::nullopt;
    const std::size_t value = begin + key.size();
    const std::size_t end = tag.find('"', value);
    if (end == std::string::npos) fail("unterminated attribute " + name + " in " + tag);
    return tag.substr(value, end - value);
  }

  std::string required(const std::string& tag, const std::string& name) const {
    auto v = attribute(tag, name);
    if (!v) fail("no " + name + " in " + tag);
    return *v;
  }

  template <class T>
  T number(const std::string& tag, const std::string& name) const {
    const std::string s = required(tag, name);
    T value{};
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || p != s.data() + s.size()) fail(name + "=\"" + s + "\" is not a number");
    return value;
  }

  // The bytes of the appended array at `offset`, checked to hold `count` values of `size` bytes.
  // (Compared by subtraction: offsets and sizes come from the file and may be near 2^64.)
  const char* block(std::uint64_t offset, std::uint64_t count, std::size_t size, const std::string& name) const {
    const std::uint64_t after_begin = text_.size() - data_begin_;
    std::uint64_t bytes = 0;
    if (offset > after_begin || after_begin - offset < sizeof bytes)
      fail("array '" + name + "' lies past the end of the file (truncated?)");
    const std::uint64_t at = data_begin_ + offset;
    std::memcpy(&bytes, text_.data() + at, sizeof bytes);
    if (count > UINT64_MAX / size || bytes != count * size)
      fail(fmt::format("array '{}' holds {} bytes, expected {} values of {} bytes", name, bytes, count, size));
    if (bytes > text_.size() - at - sizeof bytes) fail("array '" + name + "' is cut short (truncated file)");
    return text_.data() + at + sizeof bytes;
  }

  std::filesystem::path path_;
  std::string text_;
  std::uint64_t data_begin_ = 0;
};

template <class T>
std::vector<T> copy_values(const char* bytes, std::uint64_t count) {
  std::vector<T> v(count);
  std::memcpy(v.data(), bytes, count * sizeof(T));
  return v;
}

}  // namespace

VtuData read_vtu(const std::filesystem::path& path) {
  Reader r(path);
  {
    // A device (/dev/zero) would be read for ever; a folder opens but reads nothing.
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
      r.fail("not a regular file (a folder, a device or a pipe)");
    std::ifstream in(path, std::ios::binary);
    if (!in) r.fail("cannot open the file");
    std::ostringstream s;
    s << in.rdbuf();
    r.text_ = s.str();
  }
  const std::string& t = r.text_;
  const std::size_t appended = t.find("<AppendedData encoding=\"raw\">");
  const std::size_t vtk = t.find("<VTKFile ");
  if (vtk == std::string::npos || appended == std::string::npos || vtk > appended)
    r.fail("not a VTU frame written by demcp (no <VTKFile> header with raw <AppendedData>)");
  const std::size_t underscore = t.find('_', appended);
  if (underscore == std::string::npos) r.fail("no '_' starting the appended data");
  r.data_begin_ = underscore + 1;
  const std::string header = t.substr(0, appended);

  const std::string file_tag = header.substr(vtk, header.find('>', vtk) - vtk);
  if (r.attribute(file_tag, "type") != "UnstructuredGrid" || r.attribute(file_tag, "header_type") != "UInt64" ||
      r.attribute(file_tag, "byte_order") != "LittleEndian")
    r.fail("not a VTU frame written by demcp (needs an UnstructuredGrid, header_type UInt64, LittleEndian)");
  const std::size_t piece = header.find("<Piece ");
  if (piece == std::string::npos) r.fail("no <Piece>");
  const std::string piece_tag = header.substr(piece, header.find('>', piece) - piece);
  VtuData d;
  d.n_points = r.number<std::size_t>(piece_tag, "NumberOfPoints");
  const auto n_cells = r.number<std::size_t>(piece_tag, "NumberOfCells");
  if (n_cells < d.n_points) r.fail(fmt::format("{} cells for {} points: not a demcp frame", n_cells, d.n_points));
  // Each cell has a byte in the types array: this bounds the counts, so the sizes below cannot overflow.
  if (n_cells > t.size()) r.fail(fmt::format("{} cells: more than the file's {} bytes can hold", n_cells, t.size()));
  d.n_lines = n_cells - d.n_points;

  const auto section_of = [&](std::size_t at) -> std::string {
    for (const char* s : {"Cells", "Points", "CellData", "PointData"}) {
      const std::size_t open = header.rfind(std::string("<") + s + ">", at);
      const std::size_t close = header.rfind(std::string("</") + s + ">", at);
      if (open != std::string::npos && (close == std::string::npos || close < open)) return s;
    }
    return "";
  };
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  bool have_points = false;
  for (std::size_t at = header.find("<DataArray "); at != std::string::npos; at = header.find("<DataArray ", at + 1)) {
    const std::string tag = header.substr(at, header.find('>', at) - at);
    const std::string section = section_of(at);
    const std::string type = r.required(tag, "type");
    const std::string name = r.attribute(tag, "Name").value_or("");
    const int components = r.number<int>(tag, "NumberOfComponents");
    const auto offset = r.number<std::uint64_t>(tag, "offset");
    if (r.attribute(tag, "format") != "appended") r.fail("array '" + name + "' is not in the appended block");
    if (components < 1) r.fail("array '" + name + "' has NumberOfComponents < 1");
    if (section == "Points") {
      if (type != "Float64" || components != 3) r.fail("Points must be Float64 with 3 components");
      d.xyz = copy_values<double>(r.block(offset, 3 * d.n_points, sizeof(double), "Points"), 3 * d.n_points);
      have_points = true;
    } else if (section == "Cells") {
      if (name == "connectivity" && type == "Int64")
        connectivity = copy_values<std::int64_t>(r.block(offset, d.n_points + 2 * d.n_lines, 8, name),
                                                 d.n_points + 2 * d.n_lines);
      else if (name == "offsets" && type == "Int64")
        offsets = copy_values<std::int64_t>(r.block(offset, n_cells, 8, name), n_cells);
      else if (name == "types" && type == "UInt8")
        types = copy_values<std::uint8_t>(r.block(offset, n_cells, 1, name), n_cells);
      else
        r.fail("unexpected cell array '" + name + "' of type " + type);
    } else if (section == "PointData" || section == "CellData") {
      const bool per_point = section == "PointData";
      const std::uint64_t n = per_point ? d.n_points : n_cells;
      if (static_cast<std::uint64_t>(components) > UINT64_MAX / std::max<std::uint64_t>(n, 1))
        r.fail(fmt::format("array '{}' of {} components for {} items overflows", name, components, n));
      const std::uint64_t count = n * static_cast<std::uint64_t>(components);
      VtuData::Array a;
      a.components = components;
      if (type == "Float64") {
        a.values = copy_values<double>(r.block(offset, count, sizeof(double), name), count);
      } else if (type == "Int32") {
        const auto ints = copy_values<std::int32_t>(r.block(offset, count, sizeof(std::int32_t), name), count);
        a.values.assign(ints.begin(), ints.end());
      } else {
        r.fail("array '" + name + "' has type " + type + " (demcp writes Float64 and Int32)");
      }
      // Cell arrays cover the vertex cells first; keep the lines' values only.
      if (!per_point) a.values.erase(a.values.begin(), a.values.begin() + static_cast<std::ptrdiff_t>(d.n_points * components));
      (per_point ? d.point_fields : d.cell_fields)[name] = std::move(a);
    } else {
      r.fail("array '" + name + "' outside PointData, CellData, Points and Cells");
    }
  }
  if (!have_points || offsets.size() != n_cells || types.size() != n_cells ||
      connectivity.size() != d.n_points + 2 * d.n_lines)
    r.fail("missing Points or Cells arrays");
  // demcp's layout: vertex k is point k, then each line joins two points.
  for (std::size_t k = 0; k < d.n_points; ++k)
    if (types[k] != 1 || connectivity[k] != static_cast<std::int64_t>(k) || offsets[k] != static_cast<std::int64_t>(k + 1))
      r.fail(fmt::format("cell {} is not the vertex of point {}: not a demcp frame", k, k));
  for (std::size_t b = 0; b < d.n_lines; ++b) {
    const std::size_t c = d.n_points + b;
    if (types[c] != 3 || offsets[c] != static_cast<std::int64_t>(d.n_points + 2 * b + 2))
      r.fail(fmt::format("cell {} is not a line: not a demcp frame", c));
  }
  d.lines.assign(connectivity.begin() + static_cast<std::ptrdiff_t>(d.n_points), connectivity.end());
  for (const std::int64_t p : d.lines)
    if (p < 0 || static_cast<std::uint64_t>(p) >= d.n_points) r.fail(fmt::format("a line joins point {} of {}", p, d.n_points));
  return d;
}

}  // namespace demcp
