// SPDX-License-Identifier: MIT
#include "demcp/io/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>

#include "demcp/io/atomic_file.hpp"
#include "demcp/util/error.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;

// Sections are the arrays' in-memory bytes, so the file is little-endian only on a little-endian host;
// a big-endian port would byte-swap in Writer::bytes and Reader::bytes.
static_assert(std::endian::native == std::endian::little, "checkpoint format is little-endian");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 sections are 3 packed doubles");
static_assert(sizeof(Mat3) == 9 * sizeof(double), "the cell matrix is 9 packed doubles");
static_assert(sizeof(std::array<std::int8_t, 3>) == 3, "bond image sections are 3 packed bytes");
static_assert(sizeof(Motion) == 1 && sizeof(BondState) == 1, "enum sections are one byte each");

constexpr std::array<char, 8> magic = {'D', 'E', 'M', 'C', 'P', 'C', 'K', 'P'};

// Which header count a section's length must equal.
enum class Count : std::uint8_t { elements, bonds, loading_state, loading_ids, run_state, slip };

struct Counts {
  std::uint64_t elements = 0, bonds = 0, loading_state = 0, loading_ids = 0, run_state = 0, slip = 0;

  std::uint64_t of(Count c) const {
    switch (c) {
      case Count::elements: return elements;
      case Count::bonds: return bonds;
      case Count::loading_state: return loading_state;
      case Count::loading_ids: return loading_ids;
      case Count::run_state: return run_state;
      case Count::slip: return slip;
    }
    return 0;
  }
  const char* name(Count c) const {
    switch (c) {
      case Count::elements: return "n (elements)";
      case Count::bonds: return "m (bonds)";
      case Count::loading_state: return "n_loading_state";
      case Count::loading_ids: return "n_loading_ids";
      case Count::run_state: return "n_run_state";
      case Count::slip: return "n_slip";
    }
    return "";
  }
};

// The section table of format version 4 (version 3 lacked the slip sections, version 2 the bonds'
// many-body reference BRFB; version 1 also stored the bond radius and normal force): f(tag, count, array) for every stored array, in file order.
// D is CheckpointData or const CheckpointData, so writing, reading and sizing share this one list.
template <class D, class F>
void for_each_section(D& d, F&& f) {
  auto& e = d.elements;
  auto& b = d.bonds;
  f("EPOS", Count::elements, e.x);
  f("EREF", Count::elements, e.x_ref);
  f("EVEL", Count::elements, e.v);
  f("EOMG", Count::elements, e.omega);
  f("EFRC", Count::elements, e.force);
  f("ETRQ", Count::elements, e.torque);
  f("ERAD", Count::elements, e.radius);
  f("EIMS", Count::elements, e.inv_mass);
  f("EIIN", Count::elements, e.inv_inertia);
  f("EGRN", Count::elements, e.grain);
  f("EMOT", Count::elements, e.motion);
  f("BI__", Count::bonds, b.i);
  f("BJ__", Count::bonds, b.j);
  f("BIMG", Count::bonds, b.image);
  f("BGP0", Count::bonds, b.gap0);
  f("BKN_", Count::bonds, b.kn);
  f("BKS_", Count::bonds, b.ks);
  f("BTEN", Count::bonds, b.tensile_strength);
  f("BSHR", Count::bonds, b.shear_strength);
  f("BRST", Count::bonds, b.rest_length);
  f("BRFB", Count::bonds, b.ref_branch);
  f("BBRP", Count::bonds, b.branch_prev);
  f("BFS_", Count::bonds, b.fs);
  f("BMT_", Count::bonds, b.mt);
  f("BMB_", Count::bonds, b.mb);
  f("BSLP", Count::bonds, b.slip);
  f("BREF", Count::bonds, b.times_reformed);
  f("BSTA", Count::bonds, b.state);
  f("SLAT", Count::slip, d.slip_state.lattice);
  f("SXI_", Count::slip, d.slip_state.crss);
  f("SGAM", Count::slip, d.slip_state.gamma);
  f("SWRK", Count::slip, d.slip_state.plastic_work);
  f("LDST", Count::loading_state, d.loading_state);
  f("LDID", Count::loading_ids, d.loading_ids);
  f("RUNJ", Count::run_state, d.run_state_json);
}

// The scalar header fields after the counts, in file order (the cell's periodic flag is a u8 and its
// matrix 9 f64, handled by the caller).
template <class D, class F>
void for_each_scalar(D& d, F&& f) {
  f(d.dt);
  f(d.time);
  f(d.step);
  f(d.counters.broken_tension);
  f(d.counters.broken_shear);
  f(d.counters.reformed);
  f(d.counters.failed_permanently);
  f(d.counters.created);
  f(d.config_hash);
  f(d.rng_state);
}

constexpr std::uint64_t section_overhead = 4 + 4 + 8;  // tag, element size, count

// The content checks shared by the writer (never write what cannot be read back) and the reader.
std::optional<std::string> find_problem(const CheckpointData& d) {
  const Elements& e = d.elements;
  const Bonds& b = d.bonds;
  const std::size_t n = e.x.size();
  const std::size_t m = b.i.size();
  std::optional<std::string> problem;
  for_each_section(d, [&](const char* tag, Count count, const auto& array) {
    const std::size_t slip_n = d.slip_state.lattice.empty() ? 0 : n;
    const std::size_t want = count == Count::elements ? n
                             : count == Count::bonds  ? m
                             : count == Count::slip   ? slip_n
                                                      : array.size();
    if (!problem && array.size() != want) {
      problem = fmt::format("array '{}' has {} entries, expected {}", tag, array.size(), want);
    }
  });
  if (problem) return problem;

  if (!std::isfinite(d.dt) || !(d.dt > 0)) return fmt::format("time step dt = {} is not positive", d.dt);
  if (!std::isfinite(d.time)) return fmt::format("time = {} is not finite", d.time);
  if (!d.cell.H.allFinite()) return std::string("cell matrix H is not finite");
  if (d.cell.periodic && !(d.cell.H.determinant() > 0)) {
    return fmt::format("periodic cell matrix H has determinant {}, not positive", d.cell.H.determinant());
  }

  for (std::size_t k = 0; k < n; ++k) {
    const auto bad = [&](const std::string& what) { return fmt::format("element {}: {}", k, what); };
    if (!e.x[k].allFinite()) return bad("position x is not finite");
    if (!e.x_ref[k].allFinite()) return bad("reference position x_ref is not finite");
    if (!e.v[k].allFinite()) return bad("velocity v is not finite");
    if (!e.omega[k].allFinite()) return bad("angular velocity omega is not finite");
    if (!e.force[k].allFinite()) return bad("force is not finite");
    if (!e.torque[k].allFinite()) return bad("torque is not finite");
    if (!std::isfinite(e.radius[k]) || !(e.radius[k] > 0)) return bad("radius is not finite and positive");
    if (!std::isfinite(e.inv_mass[k]) || !(e.inv_mass[k] >= 0)) return bad("inv_mass is not finite and >= 0");
    if (!std::isfinite(e.inv_inertia[k]) || !(e.inv_inertia[k] >= 0)) {
      return bad("inv_inertia is not finite and >= 0");
    }
    if (static_cast<std::uint8_t>(e.motion[k]) > static_cast<std::uint8_t>(Motion::grip_top)) {
      return bad(fmt::format("motion {} is not 0 (free), 1 (grip_bottom) or 2 (grip_top)",
                             static_cast<unsigned>(e.motion[k])));
    }
  }

  for (std::size_t k = 0; k < d.slip_state.size(); ++k) {
    const auto bad = [&](const std::string& what) { return fmt::format("element {}: {}", k, what); };
    const Mat3& g = d.slip_state.lattice[k];
    if (!g.allFinite() || !((g * g.transpose() - Mat3::Identity()).norm() < 1e-6)) return bad("lattice is not a rotation");
    if (!d.slip_state.crss[k].allFinite() || !(d.slip_state.crss[k].minCoeff() > 0)) return bad("crss is not finite and positive");
    if (!d.slip_state.gamma[k].allFinite()) return bad("slip gamma is not finite");
    if (!std::isfinite(d.slip_state.plastic_work[k])) return bad("plastic_work is not finite");
  }

  const auto finite_nonnegative = [](double x) { return std::isfinite(x) && x >= 0; };
  for (std::size_t k = 0; k < m; ++k) {
    const auto bad = [&](const std::string& what) { return fmt::format("bond {}: {}", k, what); };
    if (b.i[k] >= n || b.j[k] >= n) {
      return bad(fmt::format("endpoints ({}, {}) are not both below n = {}", b.i[k], b.j[k], n));
    }
    const bool shifted = b.image[k] != std::array<std::int8_t, 3>{0, 0, 0};
    if (b.i[k] == b.j[k] && !shifted) return bad("joins an element to itself");
    if (shifted && !d.cell.periodic) return bad("has a periodic image shift in an open cell");
    if (!std::isfinite(b.gap0[k])) return bad("gap0 is not finite");
    if (!finite_nonnegative(b.kn[k]) || !finite_nonnegative(b.ks[k])) {
      return bad("stiffness kn or ks is not finite and >= 0");
    }
    if (!finite_nonnegative(b.tensile_strength[k]) || !finite_nonnegative(b.shear_strength[k])) {
      return bad("tensile or shear strength is not finite and >= 0");
    }
    if (!finite_nonnegative(b.rest_length[k])) return bad("rest_length is not finite and >= 0");
    if (!b.ref_branch[k].allFinite()) return bad("ref_branch is not finite");
    if (!b.branch_prev[k].allFinite()) return bad("branch_prev is not finite");
    if (!std::isfinite(b.mt[k])) return bad("mt is not finite");
    if (!b.fs[k].allFinite() || !b.mb[k].allFinite()) return bad("fs or mb is not finite");
    if (!b.slip[k].allFinite()) return bad("slip is not finite");
    if (static_cast<std::uint8_t>(b.state[k]) > static_cast<std::uint8_t>(BondState::failed)) {
      return bad(fmt::format("state {} is not 0 (intact) or 1 (failed)", static_cast<unsigned>(b.state[k])));
    }
  }
  return std::nullopt;
}

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}

  void bytes(const void* data, std::size_t size) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    crc_ = crc32({static_cast<const std::byte*>(data), size}, crc_);
  }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  std::uint32_t crc() const { return crc_; }

 private:
  std::ostream& out_;
  std::uint32_t crc_ = 0;
};

// Reads forward through the file, counting what is left so that no read, and no allocation sized by
// the file's own numbers, goes beyond its end.
class Reader {
 public:
  explicit Reader(const fs::path& path) : path_(path) {
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) fail("cannot open: no such file");
    if (!fs::is_regular_file(status)) fail("not a regular file");
    size_ = fs::file_size(path, ec);
    if (ec) fail("cannot read its size: " + ec.message());
    in_.open(path, std::ios::binary);
    if (!in_) fail(std::string("cannot open: ") + std::strerror(errno));
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("checkpoint '" + path_.string() + "': " + what);
  }

  std::uint64_t size() const { return size_; }
  std::uint64_t remaining() const { return size_ - pos_; }
  std::uint32_t crc() const { return crc_; }

  void bytes(void* data, std::size_t size, std::string_view what) {
    if (size > remaining()) {
      fail(fmt::format("truncated: {} needs {} bytes at offset {}, the file has {} bytes", what, size,
                       pos_, size_));
    }
    in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
    if (!in_) fail(fmt::format("read error at offset {} ({})", pos_, what));
    crc_ = crc32({static_cast<const std::byte*>(data), size}, crc_);
    pos_ += size;
  }
  template <class T>
  T value(std::string_view what) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    bytes(&v, sizeof v, what);
    return v;
  }

 private:
  fs::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t pos_ = 0;
  std::uint32_t crc_ = 0;
};

// A tag as read, printable whatever its bytes.
std::string printable(const std::array<char, 4>& tag) {
  std::string out;
  for (const char c : tag) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
  }
  return out;
}

constexpr std::array<std::uint32_t, 256> crc_table = [] {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t k = 0; k < 256; ++k) {
    std::uint32_t c = k;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[k] = c;
  }
  return table;
}();

std::optional<std::uint64_t> step_of(const std::string& name) {
  constexpr std::string_view prefix = "checkpoint_";
  constexpr std::string_view suffix = ".bin";
  if (name.size() < prefix.size() + 12 + suffix.size()) return std::nullopt;
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return std::nullopt;
  const std::string_view digits(name.data() + prefix.size(), name.size() - prefix.size() - suffix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  std::uint64_t step = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), step);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return step;
}

}  // namespace

std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc) {
  crc = ~crc;
  for (const std::byte b : bytes) crc = crc_table[(crc ^ static_cast<std::uint8_t>(b)) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

void write_checkpoint(const std::filesystem::path& path, const CheckpointData& data) {
  if (const auto problem = find_problem(data)) {
    throw std::invalid_argument("write_checkpoint '" + path.string() + "': " + *problem);
  }
  AtomicOutputFile file(path);
  Writer w(file.stream());
  w.bytes(magic.data(), magic.size());
  w.value(checkpoint_format_version);
  w.value(static_cast<std::uint64_t>(data.elements.size()));
  w.value(static_cast<std::uint64_t>(data.bonds.size()));
  w.value(static_cast<std::uint64_t>(data.loading_state.size()));
  w.value(static_cast<std::uint64_t>(data.loading_ids.size()));
  w.value(static_cast<std::uint64_t>(data.run_state_json.size()));
  w.value(static_cast<std::uint64_t>(data.slip_state.size()));
  for_each_scalar(data, [&](const auto& v) { w.value(v); });
  w.value(static_cast<std::uint8_t>(data.cell.periodic ? 1 : 0));
  w.bytes(data.cell.H.data(), sizeof(Mat3));
  for_each_section(data, [&](const char* tag, Count, const auto& array) {
    using T = typename std::remove_cvref_t<decltype(array)>::value_type;
    w.bytes(tag, 4);
    w.value(static_cast<std::uint32_t>(sizeof(T)));
    w.value(static_cast<std::uint64_t>(array.size()));
    w.bytes(array.data(), array.size() * sizeof(T));
  });
  w.value(w.crc());
  file.commit();
}

CheckpointData read_checkpoint(const std::filesystem::path& path) {
  Reader r(path);
  if (r.size() == 0) r.fail("empty file, not a demcp checkpoint");
  std::array<char, 8> head{};
  if (r.size() < head.size()) r.fail(fmt::format("{} bytes, too short to be a demcp checkpoint", r.size()));
  r.bytes(head.data(), head.size(), "magic");
  if (head != magic) r.fail("not a demcp checkpoint (it does not start with \"DEMCPCKP\")");
  const auto version = r.value<std::uint32_t>("format version");
  if (version != checkpoint_format_version) {
    r.fail(fmt::format("the file has checkpoint format version {} ({} than this build), this build reads "
                       "version {} only",
                       version, version > checkpoint_format_version ? "newer" : "older",
                       checkpoint_format_version));
  }

  Counts counts;
  counts.elements = r.value<std::uint64_t>("header");
  counts.bonds = r.value<std::uint64_t>("header");
  counts.loading_state = r.value<std::uint64_t>("header");
  counts.loading_ids = r.value<std::uint64_t>("header");
  counts.run_state = r.value<std::uint64_t>("header");
  counts.slip = r.value<std::uint64_t>("header");
  CheckpointData d;
  for_each_scalar(d, [&](auto& v) { v = r.value<std::remove_cvref_t<decltype(v)>>("header"); });
  const auto periodic = r.value<std::uint8_t>("header");
  if (periodic > 1) r.fail(fmt::format("header: periodic flag {} is not 0 or 1", periodic));
  d.cell.periodic = periodic == 1;
  r.bytes(d.cell.H.data(), sizeof(Mat3), "header");

  // Every count is bounded by the file size (each entry takes at least one byte), so the size the
  // header implies is computed without overflow, and checked before anything is allocated.
  for (const Count c : {Count::elements, Count::bonds, Count::loading_state, Count::loading_ids,
                        Count::run_state, Count::slip}) {
    if (counts.of(c) > r.size()) {
      r.fail(fmt::format("header: {} = {} is more than a {}-byte file can hold", counts.name(c),
                         counts.of(c), r.size()));
    }
  }
  std::uint64_t expected = r.size() - r.remaining() + sizeof(std::uint32_t);
  for_each_section(d, [&](const char*, Count c, const auto& array) {
    using T = typename std::remove_cvref_t<decltype(array)>::value_type;
    expected += section_overhead + counts.of(c) * sizeof(T);
  });
  if (expected != r.size()) {
    r.fail(fmt::format("the file has {} bytes but its header (n = {}, m = {}) describes {} bytes: "
                       "truncated or corrupt",
                       r.size(), counts.elements, counts.bonds, expected));
  }

  int index = 0;
  for_each_section(d, [&](const char* tag, Count c, auto& array) {
    using T = typename std::remove_cvref_t<decltype(array)>::value_type;
    std::array<char, 4> found{};
    r.bytes(found.data(), found.size(), "section tag");
    if (std::memcmp(found.data(), tag, 4) != 0) {
      r.fail(fmt::format("section {}: tag '{}' where '{}' belongs", index, printable(found), tag));
    }
    const auto element_size = r.value<std::uint32_t>("section header");
    if (element_size != sizeof(T)) {
      r.fail(fmt::format("section '{}': element size {}, expected {}", tag, element_size, sizeof(T)));
    }
    const auto count = r.value<std::uint64_t>("section header");
    if (count != counts.of(c)) {
      r.fail(fmt::format("section '{}': {} entries, but the header says {} = {}", tag, count,
                         counts.name(c), counts.of(c)));
    }
    if (count * sizeof(T) > r.remaining()) {
      r.fail(fmt::format("truncated: section '{}' needs {} bytes, {} are left", tag, count * sizeof(T),
                         r.remaining()));
    }
    array.resize(count);
    r.bytes(array.data(), count * sizeof(T), fmt::format("section '{}'", tag));
    ++index;
  });
  const std::uint32_t content_crc = r.crc();
  const auto stored_crc = r.value<std::uint32_t>("CRC-32");
  if (stored_crc != content_crc) {
    r.fail(fmt::format("CRC-32 mismatch (stored {:08x}, content {:08x}): the file is corrupt", stored_crc,
                       content_crc));
  }
  if (const auto problem = find_problem(d)) r.fail(*problem);

  const std::size_t m = d.bonds.size();
  d.bonds.force_j.assign(m, Vec3::Zero());
  d.bonds.torque_i.assign(m, Vec3::Zero());
  d.bonds.failing.assign(m, 0);
  return d;
}

CheckpointRotation::CheckpointRotation(std::filesystem::path directory, std::size_t keep)
    : directory_(std::move(directory)), keep_(keep) {
  if (keep_ == 0) throw std::invalid_argument("CheckpointRotation: keep must be at least 1");
  fs::create_directories(directory_);
}

std::string CheckpointRotation::file_name(std::uint64_t step) {
  return fmt::format("checkpoint_{:012d}.bin", step);
}

std::vector<std::filesystem::path> CheckpointRotation::list() const {
  std::vector<std::pair<std::uint64_t, fs::path>> found;
  for (const auto& entry : fs::directory_iterator(directory_)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (const auto step = step_of(name)) found.emplace_back(*step, entry.path());
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> paths;
  paths.reserve(found.size());
  for (auto& [step, path] : found) paths.push_back(std::move(path));
  return paths;
}

std::optional<std::filesystem::path> CheckpointRotation::latest() const {
  auto all = list();
  if (all.empty()) return std::nullopt;
  return all.back();
}

// The file just written is never deleted, even where a higher-step file exists (a run resumed from
// an older checkpoint): the oldest others go first.
std::filesystem::path CheckpointRotation::write(std::uint64_t step, const CheckpointData& data) {
  const fs::path path = directory_ / file_name(step);
  write_checkpoint(path, data);
  auto all = list();
  std::size_t excess = all.size() > keep_ ? all.size() - keep_ : 0;
  for (const fs::path& old : all) {
    if (excess == 0) break;
    if (old == path) continue;
    fs::remove(old);
    --excess;
  }
  return path;
}

}  // namespace demcp
