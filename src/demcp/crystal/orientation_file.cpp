// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "demcp/crystal/grains.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

std::vector<Quat> read_orientation_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open orientation file (key 'grains.orientation_file')");
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(fmt::format("{}:{}: {} (key 'grains.orientation_file')", path, line_no, what));
  };
  enum class Kind { none, euler, quaternion } kind = Kind::none;
  std::vector<int> column;  // file column of phi1, Phi, phi2 or of w, x, y, z
  std::vector<Quat> out;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (kind == Kind::none) {
      const auto find = [&](std::initializer_list<const char*> names) {
        std::vector<int> at;
        for (const char* name : names) {
          const auto it = std::find(tokens.begin(), tokens.end(), name);
          at.push_back(it == tokens.end() ? -1 : static_cast<int>(it - tokens.begin()));
        }
        return at;
      };
      const std::vector<int> euler = find({"phi1", "Phi", "phi2"}), quaternion = find({"w", "x", "y", "z"});
      const auto complete = [](const std::vector<int>& at) { return std::ranges::all_of(at, [](int k) { return k >= 0; }); };
      if (complete(euler)) {
        kind = Kind::euler;
        column = euler;
      } else if (complete(quaternion)) {
        kind = Kind::quaternion;
        column = quaternion;
      } else {
        fail("the header must name the columns phi1, Phi, phi2 (Bunge Euler angles, degrees) or w, x, y, z "
             "(quaternion, w first)");
      }
      continue;
    }
    std::vector<double> v;
    for (int k : column) {
      if (k >= static_cast<int>(tokens.size())) fail(fmt::format("expected {} columns, found {}", column.size(), tokens.size()));
      char* end = nullptr;
      const double value = std::strtod(tokens[static_cast<std::size_t>(k)].c_str(), &end);
      if (end == tokens[static_cast<std::size_t>(k)].c_str() || *end != '\0' || !std::isfinite(value))
        fail(fmt::format("'{}' (column {}) is not a number", tokens[static_cast<std::size_t>(k)], k + 1));
      v.push_back(value);
    }
    if (kind == Kind::euler) {
      constexpr double deg = std::numbers::pi / 180.0;
      out.push_back(quat_from_bunge(v[0] * deg, v[1] * deg, v[2] * deg));
    } else {
      Quat q(v[0], v[1], v[2], v[3]);
      if (std::abs(q.norm() - 1.0) > 1e-3) fail(fmt::format("quaternion of norm {:.6g}, not a unit quaternion", q.norm()));
      q.normalize();
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      out.push_back(q);
    }
  }
  if (kind == Kind::none) throw InputError(path + ": no header line (key 'grains.orientation_file')");
  return out;
}

}  // namespace demcp
