// SPDX-License-Identifier: MIT
#include "demcp/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "demcp/io/atomic_file.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

// The raw appended block holds the machine's own bytes; the header promises little endian.
static_assert(std::endian::native == std::endian::little, "VTU writer assumes a little-endian host");

// Arrays are generated in chunks of this many values, so no array is copied whole.
constexpr std::size_t chunk = 8192;

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// One array of the appended block: its XML tag and a function that writes its bytes.
struct Block {
  std::string type;
  std::string name;
  int components;
  std::uint64_t bytes;
  std::function<void(std::ostream&)> write;
};

void write_bytes(std::ostream& os, const void* data, std::uint64_t bytes) {
  os.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

void write_zeros(std::ostream& os, std::uint64_t bytes) {
  static const std::array<char, chunk> zeros{};
  while (bytes > 0) {
    const std::uint64_t n = std::min<std::uint64_t>(bytes, zeros.size());
    os.write(zeros.data(), static_cast<std::streamsize>(n));
    bytes -= n;
  }
}

// Writes values f(0), f(1), ..., f(n-1) of type T through a fixed buffer.
template <class T, class F>
void write_generated(std::ostream& os, std::size_t n, F f) {
  std::array<T, chunk> buf;
  for (std::size_t begin = 0; begin < n; begin += chunk) {
    const std::size_t m = std::min(chunk, n - begin);
    for (std::size_t i = 0; i < m; ++i) buf[i] = f(begin + i);
    write_bytes(os, buf.data(), m * sizeof(T));
  }
}

void check_field(const std::string& name, int components, const void* data, std::size_t n) {
  if (components < 1) throw std::invalid_argument("VTU field '" + name + "': components must be >= 1");
  if (data == nullptr && n > 0) throw std::invalid_argument("VTU field '" + name + "': no data");
}

template <class T>
Block point_block(const std::string& type, const std::string& name, int components, const T* data,
                  std::size_t n_points) {
  check_field(name, components, data, n_points);
  const std::uint64_t bytes = n_points * static_cast<std::uint64_t>(components) * sizeof(T);
  return {type, name, components, bytes, [data, bytes](std::ostream& os) { write_bytes(os, data, bytes); }};
}

// A cell array over vertices then lines: zeros for the n_points vertex cells, then the line values.
template <class T>
Block cell_block(const std::string& type, const std::string& name, int components, const T* data,
                 std::size_t n_points, std::size_t n_lines) {
  check_field(name, components, data, n_lines);
  const std::uint64_t per_cell = static_cast<std::uint64_t>(components) * sizeof(T);
  const std::uint64_t pad = n_points * per_cell;
  const std::uint64_t given = n_lines * per_cell;
  return {type, name, components, pad + given, [data, pad, given](std::ostream& os) {
            write_zeros(os, pad);
            write_bytes(os, data, given);
          }};
}

void write_array_tag(std::ostream& os, const Block& b, std::uint64_t offset) {
  os << "        <DataArray type=\"" << b.type << '"';
  if (!b.name.empty()) os << " Name=\"" << xml_escape(b.name) << '"';
  os << " NumberOfComponents=\"" << b.components << "\" format=\"appended\" offset=\"" << offset
     << "\"/>\n";
}

}  // namespace

void write_vtu(const std::filesystem::path& path, std::size_t n_points, const double* xyz,
               const std::vector<VtuField>& point_fields, const std::vector<VtuIntField>& point_int_fields,
               std::size_t n_lines, const std::int64_t* line_connectivity,
               const std::vector<VtuField>& cell_fields, const std::vector<VtuIntField>& cell_int_fields) {
  if (n_lines > 0 && line_connectivity == nullptr) throw std::invalid_argument("VTU: lines without connectivity");
  for (std::size_t k = 0; k < 2 * n_lines; ++k) {
    const std::int64_t p = line_connectivity[k];
    if (p < 0 || static_cast<std::uint64_t>(p) >= n_points)
      throw std::invalid_argument(fmt::format("VTU: line {} joins point {}, but there are {} points", k / 2, p,
                                              n_points));
  }
  const std::size_t n_cells = n_points + n_lines;

  std::vector<Block> point_data;
  for (const auto& f : point_fields) point_data.push_back(point_block("Float64", f.name, f.components, f.data, n_points));
  for (const auto& f : point_int_fields)
    point_data.push_back(point_block("Int32", f.name, f.components, f.data, n_points));
  std::vector<Block> cell_data;
  for (const auto& f : cell_fields)
    cell_data.push_back(cell_block("Float64", f.name, f.components, f.data, n_points, n_lines));
  for (const auto& f : cell_int_fields)
    cell_data.push_back(cell_block("Int32", f.name, f.components, f.data, n_points, n_lines));
  const Block points = point_block("Float64", "Points", 3, xyz, n_points);
  // Vertex k is connectivity entry k; line b is entries n_points + 2b and n_points + 2b + 1.
  const Block connectivity{"Int64", "connectivity", 1, (n_points + 2 * n_lines) * sizeof(std::int64_t),
                           [=](std::ostream& os) {
                             write_generated<std::int64_t>(os, n_points, [](std::size_t i) {
                               return static_cast<std::int64_t>(i);
                             });
                             write_bytes(os, line_connectivity, 2 * n_lines * sizeof(std::int64_t));
                           }};
  // offsets[c] is the end of cell c in connectivity: vertices take 1 entry, lines 2.
  const Block offsets{"Int64", "offsets", 1, n_cells * sizeof(std::int64_t), [=](std::ostream& os) {
                        write_generated<std::int64_t>(os, n_cells, [n_points](std::size_t c) {
                          return static_cast<std::int64_t>(c < n_points ? c + 1 : 2 * c + 2 - n_points);
                        });
                      }};
  const Block types{"UInt8", "types", 1, n_cells, [=](std::ostream& os) {
                      write_generated<std::uint8_t>(os, n_cells, [n_points](std::size_t c) {
                        return c < n_points ? vtk_vertex : vtk_line;
                      });
                    }};

  AtomicOutputFile file(path);
  std::ostream& os = file.stream();
  std::uint64_t offset = 0;
  std::vector<const Block*> order;
  const auto tag = [&](const Block& b) {
    write_array_tag(os, b, offset);
    offset += sizeof(std::uint64_t) + b.bytes;
    order.push_back(&b);
  };
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\"" << n_cells << "\">\n"
     << "      <PointData>\n";
  for (const auto& b : point_data) tag(b);
  os << "      </PointData>\n      <CellData>\n";
  for (const auto& b : cell_data) tag(b);
  os << "      </CellData>\n      <Points>\n";
  tag(points);
  os << "      </Points>\n      <Cells>\n";
  tag(connectivity);
  tag(offsets);
  tag(types);
  os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  for (const Block* b : order) {
    const std::uint64_t bytes = b->bytes;
    write_bytes(os, &bytes, sizeof bytes);
    b->write(os);
  }
  os << "\n  </AppendedData>\n</VTKFile>\n";
  file.commit();
}

std::string pvd_frame_relative_path(std::int64_t step) { return fmt::format("frames/frame_{:06d}.vtu", step); }

PvdSeries::PvdSeries(std::filesystem::path pvd_path) : PvdSeries(std::move(pvd_path), {}) {}

PvdSeries::PvdSeries(std::filesystem::path pvd_path, std::vector<PvdEntry> entries)
    : path_(std::move(pvd_path)), entries_(std::move(entries)) {
  std::filesystem::create_directories(frame_path(0).parent_path());
  write();
}

std::filesystem::path PvdSeries::frame_path(std::int64_t step) const {
  return path_.parent_path() / pvd_frame_relative_path(step);
}

namespace {

// Value of attribute `name` inside one <DataSet .../> tag; throws if it is missing.
std::string attribute(const std::string& tag, const std::string& name, const std::filesystem::path& path) {
  const std::string key = " " + name + "=\"";
  const std::size_t begin = tag.find(key);
  if (begin == std::string::npos) throw InputError("'" + path.string() + "': DataSet without " + name);
  const std::size_t value = begin + key.size();
  const std::size_t end = tag.find('"', value);
  if (end == std::string::npos) throw InputError("'" + path.string() + "': unterminated " + name);
  return tag.substr(value, end - value);
}

PvdEntry parse_entry(const std::string& tag, const std::filesystem::path& path) {
  PvdEntry e{0, 0.0, attribute(tag, "file", path)};
  const std::string time = attribute(tag, "timestep", path);
  const auto [tp, tec] = std::from_chars(time.data(), time.data() + time.size(), e.time_s);
  // The step is the number in our own frame name, frames/frame_<step>.vtu.
  const std::string prefix = "frames/frame_";
  const std::string suffix = ".vtu";
  const bool named = e.file.size() > prefix.size() + suffix.size() && e.file.starts_with(prefix) &&
                     e.file.ends_with(suffix);
  const char* digits = e.file.data() + prefix.size();
  const char* digits_end = e.file.data() + e.file.size() - suffix.size();
  const auto [sp, sec] = named ? std::from_chars(digits, digits_end, e.step) : std::from_chars_result{};
  if (tec != std::errc() || tp != time.data() + time.size() || !named || sec != std::errc() || sp != digits_end)
    throw InputError("'" + path.string() + "': not a frame entry of this writer: " + tag);
  return e;
}

}  // namespace

PvdSeries PvdSeries::reopen(std::filesystem::path pvd_path, std::int64_t keep_up_to_step) {
  std::ifstream in(pvd_path, std::ios::binary);
  if (!in) return PvdSeries(std::move(pvd_path));
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find("<VTKFile type=\"Collection\"") == std::string::npos || s.find("</VTKFile>") == std::string::npos)
    throw InputError("'" + pvd_path.string() + "' is not a complete .pvd collection");
  std::vector<PvdEntry> kept;
  for (std::size_t at = s.find("<DataSet "); at != std::string::npos; at = s.find("<DataSet ", at + 1)) {
    const std::size_t end = s.find("/>", at);
    if (end == std::string::npos) throw InputError("'" + pvd_path.string() + "': unterminated DataSet");
    PvdEntry e = parse_entry(s.substr(at, end - at), pvd_path);
    if (e.step <= keep_up_to_step) kept.push_back(std::move(e));
  }
  return PvdSeries(std::move(pvd_path), std::move(kept));
}

void PvdSeries::append(std::int64_t step, double time_s) {
  if (step < 0) throw std::invalid_argument(fmt::format("PVD: negative step {}", step));
  if (!entries_.empty()) {
    if (step < entries_.back().step)
      throw std::invalid_argument(fmt::format("PVD: step {} after step {}", step, entries_.back().step));
    if (step == entries_.back().step) entries_.pop_back();
  }
  entries_.push_back({step, time_s, pvd_frame_relative_path(step)});
  write();
}

void PvdSeries::write() const {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <Collection>\n";
  // %.17g: the time reads back to the same double, so a reopened series rewrites identical entries.
  for (const auto& e : entries_)
    s += fmt::format("    <DataSet timestep=\"{:.17g}\" file=\"{}\"/>\n", e.time_s, e.file);
  s += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, s);
}

}  // namespace demcp
