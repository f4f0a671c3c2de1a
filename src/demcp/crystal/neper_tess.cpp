// SPDX-License-Identifier: MIT
// Neper .tess 2.x reader (neperfepx/neper doc/fileformat.rst): only **cell is interpreted; the rest of
// the file is checked to end with ***end so that a truncated file is reported, not half-read.
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "demcp/crystal/grains.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

// Whitespace-separated tokens with their line numbers, read one at a time.
class Tokens {
 public:
  explicit Tokens(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError(fmt::format("{}: cannot open the Neper tessellation file", path));
  }

  // Next token, or an empty view at the end of the file.
  std::string_view peek() {
    while (pos_ >= words_.size()) {
      std::string line;
      if (!std::getline(in_, line)) return {};
      ++line_no_;
      words_.clear();
      pos_ = 0;
      std::istringstream ss(line);
      std::string w;
      while (ss >> w) words_.push_back(w);
    }
    return words_[pos_];
  }
  std::string next(std::string_view what) {
    const std::string_view t = peek();
    if (t.empty()) fail(what);
    ++pos_;
    return std::string(t);
  }
  void expect(std::string_view keyword) {
    if (next(keyword) != keyword) fail(keyword, words_[pos_ - 1]);
  }
  double number(std::string_view what) {
    const std::string t = next(what);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) fail(what, t);
    return v;
  }
  int integer(std::string_view what) {
    const std::string t = next(what);
    int v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) fail(what, t);
    return v;
  }
  [[noreturn]] void fail(std::string_view what, std::string_view found = {}) const {
    if (found.empty())
      throw InputError(fmt::format("{}:{}: expected {} but the file ends", path_, line_no_, what));
    throw InputError(fmt::format("{}:{}: expected {} but found '{}'", path_, line_no_, what, found));
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<std::string> words_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
};

// *ori row to a passive orientation. The numbers describe, with the DAMASK/Rowenhorst conventions of
// orientation.hpp, either the passive rotation (":passive") or its inverse (":active", Neper's default,
// neut_ori_expr_desconv): Neper itself inverts passive input into its active storage (neut_ori_fscanf).
enum class OriDescriptor { quaternion, euler_bunge, rodrigues };

Quat read_orientation(Tokens& tok, OriDescriptor des, bool active) {
  Quat q;
  switch (des) {
    case OriDescriptor::quaternion: {
      const double w = tok.number("quaternion q0"), x = tok.number("quaternion q1");
      const double y = tok.number("quaternion q2"), z = tok.number("quaternion q3");
      q = Quat(w, x, y, z);
      if (!(q.norm() > 0.0)) tok.fail("a non-zero quaternion", "0 0 0 0");
      q.normalize();
      break;
    }
    case OriDescriptor::euler_bunge: {
      constexpr double deg = std::numbers::pi / 180.0;
      const double phi1 = tok.number("Euler angle phi1 (degrees)") * deg;
      const double Phi = tok.number("Euler angle Phi (degrees)") * deg;
      const double phi2 = tok.number("Euler angle phi2 (degrees)") * deg;
      q = quat_from_bunge(phi1, Phi, phi2);
      break;
    }
    case OriDescriptor::rodrigues: {
      // r = n tan(omega/2), so q = (1, r) / sqrt(1 + |r|^2).
      const double r1 = tok.number("Rodrigues r1"), r2 = tok.number("Rodrigues r2"), r3 = tok.number("Rodrigues r3");
      q = Quat(1.0, r1, r2, r3).normalized();
      break;
    }
  }
  if (active) q = q.conjugate();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

void parse_descriptor(Tokens& tok, OriDescriptor& des, bool& active) {
  const std::string d = tok.next("an orientation descriptor");
  const auto colon = d.find(':');
  const std::string name = d.substr(0, colon);
  const std::string convention = colon == std::string::npos ? "active" : d.substr(colon + 1);
  if (name == "quaternion" || name == "q")
    des = OriDescriptor::quaternion;
  else if (name == "euler-bunge" || name == "e")
    des = OriDescriptor::euler_bunge;
  else if (name == "rodrigues" || name == "R")
    des = OriDescriptor::rodrigues;
  else
    tok.fail("orientation descriptor quaternion, euler-bunge or rodrigues[:active|:passive]", d);
  if (convention != "active" && convention != "passive")
    tok.fail("orientation convention ':active' or ':passive'", d);
  active = convention == "active";
}

bool is_field(std::string_view t) { return t.size() > 1 && t[0] == '*' && t[1] != '*'; }
bool is_section(std::string_view t) { return t.size() > 2 && t.substr(0, 2) == "**"; }

}  // namespace

Tessellation read_neper_tess(const std::string& path) {
  Tokens tok(path);
  tok.expect("***tess");
  tok.expect("**format");
  const std::string format = tok.next("the format version");
  if (format.rfind("2.", 0) != 0) tok.fail("format version 2.x", format);
  tok.expect("**general");
  const int dim = tok.integer("the dimension");
  if (dim != 2 && dim != 3) tok.fail("dimension 2 or 3", std::to_string(dim));
  tok.next("the tessellation type");
  tok.expect("**cell");
  const int n = tok.integer("the number of cells");
  if (n < 1) tok.fail("a positive number of cells", std::to_string(n));

  Tessellation t;
  t.ids.resize(n);
  for (int c = 0; c < n; ++c) t.ids[c] = c + 1;
  bool have_seeds = false;
  for (std::string_view f = tok.peek(); is_field(f); f = tok.peek()) {
    const std::string field = tok.next("a field");
    if (field == "*id") {
      for (int c = 0; c < n; ++c) t.ids[c] = tok.integer("a cell id");
    } else if (field == "*seed") {
      t.seeds.assign(n, Vec3::Zero());
      t.weights.assign(n, 0.0);
      std::vector<bool> seen(n, false);
      for (int c = 0; c < n; ++c) {
        const int id = tok.integer("a seed id");
        if (id < 1 || id > n || seen[id - 1]) tok.fail(fmt::format("a new seed id in 1..{}", n), std::to_string(id));
        seen[id - 1] = true;
        for (int k = 0; k < 3; ++k) t.seeds[id - 1][k] = tok.number("a seed coordinate");
        t.weights[id - 1] = tok.number("a seed weight");
      }
      have_seeds = true;
    } else if (field == "*ori") {
      OriDescriptor des{};
      bool active = true;
      parse_descriptor(tok, des, active);
      t.orientations.resize(n);
      for (int c = 0; c < n; ++c) t.orientations[c] = read_orientation(tok, des, active);
    } else {
      // Fields not needed here (*crysym, *orispread, *weight, *lam, *mode, ...): skip their values.
      while (!tok.peek().empty() && !is_field(tok.peek()) && !is_section(tok.peek())) tok.next("a value");
    }
  }
  if (!have_seeds) tok.fail("the *seed field of **cell", tok.peek());
  for (;;) {
    const std::string w = tok.next("***end");
    if (w == "***end") break;
  }
  return t;
}

}  // namespace demcp
