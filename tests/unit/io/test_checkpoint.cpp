// SPDX-License-Identifier: MIT
// Checkpoints: a write/read round trip restores every stored bit, the file size follows the format
// table of checkpoint.hpp, and every damaged or foreign file is refused with an InputError naming it
// (truncation, any flipped byte: CRC-32 detects every error within 32 consecutive bits). Rotation
// keeps the newest K and ignores the temporaries of a killed write.
#include "demcp/io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "demcp/util/error.hpp"

namespace demcp {
namespace {

namespace fs = std::filesystem;
using limits = std::numeric_limits<double>;

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("demcp_checkpoint_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Random finite doubles drawn over all bit patterns, so every exponent (denormals included) occurs.
class RandomState {
 public:
  explicit RandomState(std::uint64_t seed) : rng_(seed) {}

  double any() {
    for (;;) {
      const double x = std::bit_cast<double>(rng_());
      if (std::isfinite(x)) return x;
    }
  }
  double nonnegative() { return std::fabs(any()); }
  double positive() {
    for (;;) {
      const double x = nonnegative();
      if (x > 0) return x;
    }
  }
  Vec3 vec() { return Vec3(any(), any(), any()); }
  std::uint64_t bits() { return rng_(); }
  std::uint32_t below(std::uint32_t n) { return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng_); }

 private:
  std::mt19937_64 rng_;
};

// Edge values placed at the start of the unconstrained and the non-negative fields.
const std::vector<double> edge_any = {-0.0, 0.0, limits::denorm_min(), -limits::denorm_min(), limits::max(),
                                      limits::lowest(), limits::min(), -limits::min()};
const std::vector<double> edge_nonnegative = {-0.0, 0.0, limits::denorm_min(), limits::max(), limits::min()};

template <class Draw>
void fill(std::vector<double>& v, std::size_t n, const std::vector<double>& edges, Draw draw) {
  v.resize(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = k < edges.size() ? edges[k] : draw();
}

void fill(std::vector<Vec3>& v, std::size_t n, RandomState& r) {
  v.resize(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = k < edge_any.size() ? Vec3::Constant(edge_any[k]) : r.vec();
}

CheckpointData random_data(std::size_t n, std::size_t m, std::uint64_t seed) {
  RandomState r(seed);
  CheckpointData d;
  Elements& e = d.elements;
  for (auto* v : {&e.x, &e.x_ref, &e.v, &e.omega, &e.force, &e.torque}) fill(*v, n, r);
  fill(e.radius, n, {limits::denorm_min(), limits::max(), limits::min()}, [&] { return r.positive(); });
  fill(e.inv_mass, n, edge_nonnegative, [&] { return r.nonnegative(); });
  fill(e.inv_inertia, n, edge_nonnegative, [&] { return r.nonnegative(); });
  for (std::size_t k = 0; k < n; ++k) {
    e.grain.push_back(static_cast<std::int32_t>(r.bits()));
    e.motion.push_back(static_cast<Motion>(r.below(3)));
  }

  Bonds& b = d.bonds;
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t i = r.below(static_cast<std::uint32_t>(n));
    std::uint32_t j = r.below(static_cast<std::uint32_t>(n - 1));
    j += j >= i ? 1 : 0;
    b.i.push_back(i);
    b.j.push_back(j);
    b.image.push_back({static_cast<std::int8_t>(r.below(3)), static_cast<std::int8_t>(-1),
                       static_cast<std::int8_t>(r.below(256) - 128)});
    b.times_reformed.push_back(static_cast<std::uint16_t>(r.bits()));
    b.state.push_back(static_cast<BondState>(r.below(2)));
  }
  fill(b.gap0, m, edge_any, [&] { return r.any(); });
  for (auto* v : {&b.kn, &b.ks, &b.tensile_strength, &b.shear_strength, &b.rest_length}) {
    fill(*v, m, edge_nonnegative, [&] { return r.nonnegative(); });
  }
  fill(b.mt, m, edge_any, [&] { return r.any(); });
  for (auto* v : {&b.ref_branch, &b.branch_prev, &b.fs, &b.mb, &b.slip}) fill(*v, m, r);

  d.cell.periodic = true;
  d.cell.H << 1e-3, 2e-5, 0, -3e-5, 2e-3, 1e-5, 0, 0, 3e-3;
  d.dt = r.positive();
  d.time = -0.0;
  d.step = r.bits();
  d.counters = {r.bits(), r.bits(), r.bits(), r.bits(), r.bits()};
  d.config_hash = r.bits();
  d.rng_state = r.bits();
  SlipState& sl = d.slip_state;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = static_cast<double>(r.below(1u << 20)) * 1e-5;
    sl.lattice.push_back(Eigen::AngleAxisd(angle, Vec3(1.0, static_cast<double>(k % 3), 2.0).normalized()).toRotationMatrix());
    SlipVector xi, gamma;
    for (int a = 0; a < slip_system_count; ++a) {
      xi[a] = r.positive();
      gamma[a] = r.any();
    }
    sl.crss.push_back(xi);
    sl.gamma.push_back(gamma);
  }
  fill(sl.plastic_work, n, edge_any, [&] { return r.any(); });
  fill(d.loading_state, 23, edge_any, [&] { return r.any(); });
  for (int k = 0; k < 37; ++k) d.loading_ids.push_back(static_cast<std::uint32_t>(r.bits()));
  d.run_state_json = std::string("{\"peak_stress\": 1.5e9, \"phase\": \"tensile\", \"note\": \"\xc3\xa9\"}") +
                     std::string(1, '\0') + "tail";
  return d;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(),
                                                                static_cast<std::streamsize>(bytes.size()));
}

// The InputError message of reading `path`, or a test failure if there is none.
std::string read_error(const fs::path& path) {
  try {
    read_checkpoint(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError reading " << path;
  return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The format of checkpoint.hpp restated: header bytes and the sections with their element sizes.
constexpr std::size_t header_bytes = 8 + 4 + 6 * 8 + 2 * 8 + 8 + 5 * 8 + 2 * 8 + 1 + 9 * 8;
constexpr std::size_t periodic_flag_offset = header_bytes - 1 - 9 * 8;
struct SectionSpec {
  const char* tag;
  std::size_t element_size;
  char count;  // n elements, m bonds, l slip state, s loading_state, i loading_ids, j run_state_json
};
const std::vector<SectionSpec> sections = {
    {"EPOS", 24, 'n'}, {"EREF", 24, 'n'}, {"EVEL", 24, 'n'}, {"EOMG", 24, 'n'}, {"EFRC", 24, 'n'},
    {"ETRQ", 24, 'n'}, {"ERAD", 8, 'n'},  {"EIMS", 8, 'n'},  {"EIIN", 8, 'n'},  {"EGRN", 4, 'n'},
    {"EMOT", 1, 'n'},  {"BI__", 4, 'm'},  {"BJ__", 4, 'm'},  {"BIMG", 3, 'm'},  {"BGP0", 8, 'm'},
    {"BKN_", 8, 'm'},  {"BKS_", 8, 'm'},  {"BTEN", 8, 'm'},  {"BSHR", 8, 'm'},  {"BRST", 8, 'm'},
    {"BRFB", 24, 'm'}, {"BBRP", 24, 'm'}, {"BFS_", 24, 'm'}, {"BMT_", 8, 'm'},
    {"BMB_", 24, 'm'}, {"BSLP", 24, 'm'}, {"BREF", 2, 'm'},  {"BSTA", 1, 'm'},  {"SLAT", 72, 'l'},
    {"SXI_", 96, 'l'}, {"SGAM", 96, 'l'}, {"SWRK", 8, 'l'},  {"LDST", 8, 's'},
    {"LDID", 4, 'i'},  {"RUNJ", 1, 'j'}};

std::size_t count_of(const CheckpointData& d, char c) {
  switch (c) {
    case 'n': return d.elements.size();
    case 'm': return d.bonds.size();
    case 'l': return d.slip_state.size();
    case 's': return d.loading_state.size();
    case 'i': return d.loading_ids.size();
    default: return d.run_state_json.size();
  }
}

// File offset of the first data byte of section `tag`.
std::size_t section_data_offset(const CheckpointData& d, const std::string& tag) {
  std::size_t offset = header_bytes;
  for (const SectionSpec& s : sections) {
    if (tag == s.tag) return offset + 16;
    offset += 16 + s.element_size * count_of(d, s.count);
  }
  ADD_FAILURE() << "no section " << tag;
  return 0;
}

// Replaces the trailing CRC-32 so that only the patched content, not the checksum, is wrong.
void reseal(std::string& bytes) {
  const std::uint32_t crc = crc32(std::as_bytes(std::span(bytes.data(), bytes.size() - 4)));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
}

template <class T>
void patch(std::string& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

TEST(Crc32, MatchesTheStandardCheckValueAndContinues) {
  // The CRC-32/ISO-HDLC check value of "123456789" (CRC catalogue, Greg Cook).
  const std::string text = "123456789";
  EXPECT_EQ(crc32(std::as_bytes(std::span(text.data(), text.size()))), 0xCBF43926u);
  const std::uint32_t head = crc32(std::as_bytes(std::span(text.data(), 4)));
  EXPECT_EQ(crc32(std::as_bytes(std::span(text.data() + 4, 5)), head), 0xCBF43926u);
  EXPECT_EQ(crc32({}), 0u);
}

TEST_F(Checkpoint, RoundTripRestoresEveryBit) {
  const CheckpointData d = random_data(1000, 3000, 7);
  const fs::path path = dir_ / "c.bin";
  write_checkpoint(path, d);
  const CheckpointData r = read_checkpoint(path);

  const Elements &a = d.elements, &b = r.elements;
  EXPECT_TRUE(same_bytes(a.x, b.x));
  EXPECT_TRUE(same_bytes(a.x_ref, b.x_ref));
  EXPECT_TRUE(same_bytes(a.v, b.v));
  EXPECT_TRUE(same_bytes(a.omega, b.omega));
  EXPECT_TRUE(same_bytes(a.force, b.force));
  EXPECT_TRUE(same_bytes(a.torque, b.torque));
  EXPECT_TRUE(same_bytes(a.radius, b.radius));
  EXPECT_TRUE(same_bytes(a.inv_mass, b.inv_mass));
  EXPECT_TRUE(same_bytes(a.inv_inertia, b.inv_inertia));
  EXPECT_TRUE(same_bytes(a.grain, b.grain));
  EXPECT_TRUE(same_bytes(a.motion, b.motion));

  const Bonds &p = d.bonds, &q = r.bonds;
  EXPECT_TRUE(same_bytes(p.i, q.i));
  EXPECT_TRUE(same_bytes(p.j, q.j));
  EXPECT_TRUE(same_bytes(p.image, q.image));
  EXPECT_TRUE(same_bytes(p.gap0, q.gap0));
  EXPECT_TRUE(same_bytes(p.kn, q.kn));
  EXPECT_TRUE(same_bytes(p.ks, q.ks));
  EXPECT_TRUE(same_bytes(p.tensile_strength, q.tensile_strength));
  EXPECT_TRUE(same_bytes(p.shear_strength, q.shear_strength));
  EXPECT_TRUE(same_bytes(p.rest_length, q.rest_length));
  EXPECT_TRUE(same_bytes(p.ref_branch, q.ref_branch));
  EXPECT_TRUE(same_bytes(p.branch_prev, q.branch_prev));
  EXPECT_TRUE(same_bytes(p.fs, q.fs));
  EXPECT_TRUE(same_bytes(p.mt, q.mt));
  EXPECT_TRUE(same_bytes(p.mb, q.mb));
  EXPECT_TRUE(same_bytes(p.slip, q.slip));
  EXPECT_TRUE(same_bytes(p.times_reformed, q.times_reformed));
  EXPECT_TRUE(same_bytes(p.state, q.state));
  EXPECT_TRUE(same_bytes(d.slip_state.lattice, r.slip_state.lattice));
  EXPECT_TRUE(same_bytes(d.slip_state.crss, r.slip_state.crss));
  EXPECT_TRUE(same_bytes(d.slip_state.gamma, r.slip_state.gamma));
  EXPECT_TRUE(same_bytes(d.slip_state.plastic_work, r.slip_state.plastic_work));
  // The per-step outputs are not stored: sized for the next force evaluation, zero.
  EXPECT_EQ(q.force_j.size(), 3000u);
  EXPECT_EQ(q.torque_i.size(), 3000u);
  EXPECT_EQ(q.failing, std::vector<std::uint8_t>(3000, 0));

  EXPECT_EQ(r.cell.periodic, d.cell.periodic);
  EXPECT_EQ(std::memcmp(r.cell.H.data(), d.cell.H.data(), sizeof(Mat3)), 0);
  EXPECT_TRUE(same_bits(r.dt, d.dt));
  EXPECT_TRUE(same_bits(r.time, d.time));  // -0.0 keeps its sign
  EXPECT_EQ(r.step, d.step);
  EXPECT_EQ(r.counters.broken_tension, d.counters.broken_tension);
  EXPECT_EQ(r.counters.broken_shear, d.counters.broken_shear);
  EXPECT_EQ(r.counters.reformed, d.counters.reformed);
  EXPECT_EQ(r.counters.failed_permanently, d.counters.failed_permanently);
  EXPECT_EQ(r.counters.created, d.counters.created);
  EXPECT_EQ(r.config_hash, d.config_hash);
  EXPECT_EQ(r.rng_state, d.rng_state);
  EXPECT_TRUE(same_bytes(r.loading_state, d.loading_state));
  EXPECT_EQ(r.loading_ids, d.loading_ids);
  EXPECT_EQ(r.run_state_json, d.run_state_json);  // embedded NUL and UTF-8 kept
}

TEST_F(Checkpoint, EmptyStateRoundTrips) {
  CheckpointData d;
  d.dt = 1e-9;
  const fs::path path = dir_ / "empty.bin";
  write_checkpoint(path, d);
  const CheckpointData r = read_checkpoint(path);
  EXPECT_EQ(r.elements.size(), 0u);
  EXPECT_EQ(r.bonds.size(), 0u);
  EXPECT_FALSE(r.cell.periodic);
  EXPECT_EQ(fs::file_size(path), header_bytes + sections.size() * 16 + 4);
}

TEST_F(Checkpoint, FileSizeFollowsTheFormatTable) {
  const CheckpointData d = random_data(1000, 3000, 11);
  const fs::path path = dir_ / "c.bin";
  write_checkpoint(path, d);
  std::size_t per_element = 0, per_bond = 0, per_slip = 0, predicted = header_bytes + 4;
  for (const SectionSpec& s : sections) {
    predicted += 16 + s.element_size * count_of(d, s.count);
    per_element += s.count == 'n' ? s.element_size : 0;
    per_bond += s.count == 'm' ? s.element_size : 0;
    per_slip += s.count == 'l' ? s.element_size : 0;
  }
  // The sizes the header comment documents, and the field types they come from.
  EXPECT_EQ(per_element, 6 * sizeof(Vec3) + 3 * sizeof(double) + sizeof(std::int32_t) + sizeof(Motion));
  EXPECT_EQ(per_element, 173u);
  EXPECT_EQ(per_bond, 2 * sizeof(std::uint32_t) + sizeof(std::array<std::int8_t, 3>) + 7 * sizeof(double) +
                          5 * sizeof(Vec3) + sizeof(std::uint16_t) + sizeof(BondState));
  EXPECT_EQ(per_bond, 190u);
  EXPECT_EQ(per_slip, sizeof(Mat3) + 2 * sizeof(SlipVector) + sizeof(double));
  EXPECT_EQ(per_slip, 272u);
  EXPECT_EQ(header_bytes + sections.size() * 16 + 4, 777u);
  EXPECT_EQ(fs::file_size(path), predicted);
}

TEST_F(Checkpoint, EveryTruncationIsRefused) {
  const CheckpointData d = random_data(1000, 3000, 13);
  const fs::path good = dir_ / "good.bin";
  write_checkpoint(good, d);
  const std::string bytes = read_bytes(good);
  const fs::path cut = dir_ / "cut.bin";
  std::vector<std::size_t> lengths;
  for (std::size_t k = 0; k < 50; ++k) lengths.push_back(k * bytes.size() / 50);
  lengths.push_back(bytes.size() - 1);
  for (const std::size_t length : lengths) {
    write_bytes(cut, bytes.substr(0, length));
    EXPECT_TRUE(contains(read_error(cut), cut.string())) << "length " << length;
  }
}

TEST_F(Checkpoint, AnyFlippedByteIsRefused) {
  const CheckpointData d = random_data(1000, 3000, 17);
  const fs::path good = dir_ / "good.bin";
  write_checkpoint(good, d);
  const std::string bytes = read_bytes(good);
  const fs::path bad = dir_ / "bad.bin";
  std::mt19937 rng(5);
  for (std::size_t k = 0; k < 200; ++k) {
    const std::size_t at = k * (bytes.size() - 1) / 199;
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ static_cast<char>(1 + rng() % 255));
    write_bytes(bad, flipped);
    EXPECT_TRUE(contains(read_error(bad), bad.string())) << "byte " << at;
  }
}

TEST_F(Checkpoint, ForeignFilesAreRefusedNamingTheFile) {
  const fs::path png = dir_ / "image.png";
  // The PNG signature and the start of an IHDR chunk, NUL bytes included.
  constexpr char png_head[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0";
  write_bytes(png, std::string(png_head, sizeof png_head - 1));
  const std::string png_error = read_error(png);
  EXPECT_TRUE(contains(png_error, png.string())) << png_error;
  EXPECT_TRUE(contains(png_error, "not a demcp checkpoint")) << png_error;

  const fs::path empty = dir_ / "empty.bin";
  write_bytes(empty, "");
  const std::string empty_error = read_error(empty);
  EXPECT_TRUE(contains(empty_error, empty.string())) << empty_error;
  EXPECT_TRUE(contains(empty_error, "empty")) << empty_error;

  const fs::path text = dir_ / "notes.txt";
  write_bytes(text, "step,time,stress\n0,0,0\n");
  const std::string text_error = read_error(text);
  EXPECT_TRUE(contains(text_error, text.string())) << text_error;
  EXPECT_TRUE(contains(text_error, "not a demcp checkpoint")) << text_error;

  const fs::path missing = dir_ / "missing.bin";
  EXPECT_TRUE(contains(read_error(missing), missing.string()));
  EXPECT_TRUE(contains(read_error(dir_), "not a regular file"));
}

TEST_F(Checkpoint, OtherFormatVersionsAreRefusedNamingBoth) {
  const fs::path path = dir_ / "c.bin";
  write_checkpoint(path, random_data(10, 20, 19));
  std::string bytes = read_bytes(path);
  patch<std::uint32_t>(bytes, 8, 5);
  write_bytes(path, bytes);
  const std::string newer = read_error(path);
  EXPECT_TRUE(contains(newer, "version 5")) << newer;
  EXPECT_TRUE(contains(newer, "newer")) << newer;
  EXPECT_TRUE(contains(newer, "reads version 4")) << newer;
  EXPECT_TRUE(contains(newer, path.string())) << newer;

  patch<std::uint32_t>(bytes, 8, 0);
  write_bytes(path, bytes);
  const std::string older = read_error(path);
  EXPECT_TRUE(contains(older, "version 0")) << older;
  EXPECT_TRUE(contains(older, "older")) << older;
}

// Damage behind a valid checksum (a writer bug, or a hand-made file) is caught by the content checks.
TEST_F(Checkpoint, InvalidContentBehindAValidChecksumIsRefused) {
  CheckpointData d = random_data(4, 3, 23);
  d.bonds.image[0] = {1, 0, 0};
  const fs::path good = dir_ / "good.bin";
  write_checkpoint(good, d);
  const std::string bytes = read_bytes(good);
  const fs::path bad = dir_ / "bad.bin";
  const auto error_after = [&](auto change) {
    std::string b = bytes;
    change(b);
    reseal(b);
    write_bytes(bad, b);
    return read_error(bad);
  };
  const auto expect_named = [](const std::string& message, const std::string& part) {
    EXPECT_TRUE(contains(message, part)) << message;
  };
  expect_named(error_after([&](std::string& b) { patch<std::uint32_t>(b, section_data_offset(d, "BJ__"), 4); }),
               "bond 0: endpoints");
  expect_named(error_after([&](std::string& b) { patch<std::uint8_t>(b, section_data_offset(d, "EMOT") + 1, 3); }),
               "element 1: motion 3");
  expect_named(error_after([&](std::string& b) {
                 patch(b, section_data_offset(d, "EPOS") + 2 * 24 + 8, limits::quiet_NaN());
               }),
               "element 2: position x is not finite");
  expect_named(error_after([&](std::string& b) { patch(b, section_data_offset(d, "ERAD"), 0.0); }),
               "element 0: radius");
  expect_named(error_after([&](std::string& b) { patch<std::uint8_t>(b, section_data_offset(d, "BSTA") + 2, 2); }),
               "bond 2: state 2");
  expect_named(error_after([&](std::string& b) {
                 patch(b, section_data_offset(d, "BFS_") + 24 + 16, limits::infinity());
               }),
               "bond 1: fs or mb");
  expect_named(error_after([&](std::string& b) { patch<std::uint8_t>(b, periodic_flag_offset, 0); }),
               "bond 0: has a periodic image shift in an open cell");
  expect_named(error_after([&](std::string& b) { patch<std::uint8_t>(b, periodic_flag_offset, 2); }),
               "periodic flag 2");
  expect_named(error_after([&](std::string& b) { std::memcpy(b.data() + section_data_offset(d, "EVEL") - 16, "EVXL", 4); }),
               "tag 'EVXL' where 'EVEL' belongs");
  expect_named(error_after([&](std::string& b) { patch(b, section_data_offset(d, "SXI_") + 96 + 8, 0.0); }),
               "element 1: crss");
  expect_named(error_after([&](std::string& b) { patch(b, section_data_offset(d, "SLAT") + 72 * 3, 2.0); }),
               "element 3: lattice is not a rotation");
}

// Header counts are checked against the file size before anything is allocated: a count of 2^62
// elements is refused, not attempted (the test would run out of memory otherwise).
TEST_F(Checkpoint, HugeCountsAreRefusedBeforeAllocating) {
  const fs::path path = dir_ / "c.bin";
  write_checkpoint(path, random_data(10, 20, 29));
  std::string bytes = read_bytes(path);
  for (const std::size_t at : {12, 20, 28, 36, 44, 52}) {
    std::string b = bytes;
    patch<std::uint64_t>(b, at, std::uint64_t{1} << 62);
    reseal(b);
    write_bytes(path, b);
    EXPECT_TRUE(contains(read_error(path), "more than a")) << "count at " << at;
    patch<std::uint64_t>(b, at, 11);  // plausible, but the sections do not add up to the file
    reseal(b);
    write_bytes(path, b);
    EXPECT_TRUE(contains(read_error(path), "truncated or corrupt")) << "count at " << at;
  }
}

TEST_F(Checkpoint, WriterRefusesAStateItCouldNotReadBack) {
  CheckpointData d = random_data(10, 20, 31);
  d.elements.v.pop_back();
  const fs::path path = dir_ / "c.bin";
  EXPECT_THROW(write_checkpoint(path, d), std::invalid_argument);
  d = random_data(10, 20, 31);
  d.bonds.i[3] = 10;
  EXPECT_THROW(write_checkpoint(path, d), std::invalid_argument);
  d = random_data(10, 20, 31);
  d.dt = 0;
  EXPECT_THROW(write_checkpoint(path, d), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir_));  // no temporary left either
}

TEST_F(Checkpoint, RotationKeepsTheNewestK) {
  CheckpointRotation rotation(dir_ / "checkpoint", 3);
  EXPECT_FALSE(rotation.latest().has_value());
  CheckpointData d = random_data(20, 40, 37);
  for (std::uint64_t step = 10; step <= 60; step += 10) {
    d.step = step;
    EXPECT_EQ(rotation.write(step, d), dir_ / "checkpoint" / CheckpointRotation::file_name(step));
  }
  const std::vector<fs::path> expected = {dir_ / "checkpoint" / "checkpoint_000000000040.bin",
                                          dir_ / "checkpoint" / "checkpoint_000000000050.bin",
                                          dir_ / "checkpoint" / "checkpoint_000000000060.bin"};
  EXPECT_EQ(rotation.list(), expected);
  ASSERT_TRUE(rotation.latest().has_value());
  EXPECT_EQ(*rotation.latest(), expected.back());
  EXPECT_EQ(read_checkpoint(*rotation.latest()).step, 60u);
  EXPECT_THROW(CheckpointRotation(dir_, 0), std::invalid_argument);
}

TEST_F(Checkpoint, RotationOrdersByStepBeyondTwelveDigits) {
  CheckpointRotation rotation(dir_, 2);
  const CheckpointData d = random_data(5, 5, 41);
  rotation.write(999'999'999'999, d);
  rotation.write(1'000'000'000'000, d);
  EXPECT_EQ(CheckpointRotation::file_name(1'000'000'000'000), "checkpoint_1000000000000.bin");
  EXPECT_EQ(*rotation.latest(), dir_ / "checkpoint_1000000000000.bin");
}

// A run resumed from an older checkpoint writes a lower step than files already there: the new file
// stays, the oldest others go.
TEST_F(Checkpoint, RotationNeverDeletesTheFileJustWritten) {
  CheckpointRotation rotation(dir_, 2);
  const CheckpointData d = random_data(5, 5, 43);
  rotation.write(200, d);
  rotation.write(300, d);
  rotation.write(100, d);
  EXPECT_EQ(rotation.list(), (std::vector<fs::path>{dir_ / "checkpoint_000000000100.bin",
                                                    dir_ / "checkpoint_000000000300.bin"}));
}

TEST_F(Checkpoint, LeftoverTemporaryFilesAreIgnored) {
  CheckpointRotation rotation(dir_, 2);
  const CheckpointData d = random_data(5, 5, 47);
  rotation.write(10, d);
  // What a write killed before its rename leaves: a partial file under the temporary name.
  const fs::path temp = dir_ / "checkpoint_000000000020.bin.tmp.99999";
  write_bytes(temp, read_bytes(dir_ / "checkpoint_000000000010.bin").substr(0, 100));
  write_bytes(dir_ / "notes.txt", "not a checkpoint");
  EXPECT_EQ(*rotation.latest(), dir_ / "checkpoint_000000000010.bin");
  rotation.write(30, d);
  rotation.write(40, d);
  EXPECT_EQ(rotation.list(), (std::vector<fs::path>{dir_ / "checkpoint_000000000030.bin",
                                                    dir_ / "checkpoint_000000000040.bin"}));
  EXPECT_EQ(*rotation.latest(), dir_ / "checkpoint_000000000040.bin");
  EXPECT_TRUE(fs::exists(temp));  // not the rotation's to delete: it may be another writer's
}

}  // namespace
}  // namespace demcp
