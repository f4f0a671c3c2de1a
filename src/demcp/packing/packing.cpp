// SPDX-License-Identifier: MIT
#include "demcp/packing/packing.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>

#include "demcp/neighbor/pair_search.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

double uniform01(std::uint64_t& state) {
  // splitmix64: a fixed, portable sequence.
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

double solid_fraction(const Packing& p) {
  double v = 0;
  for (double r : p.radius) v += 4.0 / 3.0 * M_PI * r * r * r;
  return v / p.cell.volume();
}

namespace {
// One Gauss–Seidel sweep: each overlapping pair, in the fixed order of the cell walk, is pushed apart
// along its line of centres at once, shared inversely to volume; returns the largest overlap relative
// to the contact distance. Updating in place converges far faster than a Jacobi sweep near jamming.
double relax_overlaps(std::vector<Vec3>& x, const std::vector<double>& r, double scale, const Cell& cell,
                      double r_max) {
  double worst = 0;
  const std::vector<Vec3>& positions = x;
  for_each_pair(positions, 2.0 * r_max * scale, cell,
                [&](std::uint32_t i, std::uint32_t j, const Vec3& branch, const std::array<std::int8_t, 3>&) {
                  const double contact = scale * (r[i] + r[j]);
                  const double d = branch.norm();
                  const double overlap = contact - d;
                  if (overlap <= 0) return;
                  worst = std::max(worst, overlap / contact);
                  const Vec3 n = d > 0 ? Vec3(branch / d) : Vec3(1, 0, 0);
                  const double vi = r[i] * r[i] * r[i], vj = r[j] * r[j] * r[j];
                  x[i] -= (overlap * vj / (vi + vj)) * n;
                  x[j] += (overlap * vi / (vi + vj)) * n;
                });
  const Vec3 box = cell.H.diagonal();
  for (Vec3& p : x)
    for (int k = 0; k < 3; ++k) p[k] -= box[k] * std::floor(p[k] / box[k]);
  return worst;
}
}  // namespace

Packing random_packing(const RandomPackingParams& p) {
  if (!(p.radius_min > 0) || p.radius_max < p.radius_min)
    throw InputError("packing: need 0 < radius_min <= radius_max");
  Packing out;
  out.cell.periodic = true;
  out.cell.H = p.box.asDiagonal();
  const double a = p.radius_min, b = p.radius_max;
  const double mean_r3 = (a == b) ? a * a * a : (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
  const double volume = out.cell.volume();
  const auto n = static_cast<std::size_t>(std::llround(volume * (1.0 - p.porosity) / (4.0 / 3.0 * M_PI * mean_r3)));
  std::uint64_t rng = p.seed * 0x2545f4914f6cdd1dULL + 12345;
  out.x.resize(n);
  out.radius.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) out.x[i][k] = uniform01(rng) * p.box[k];
    out.radius[i] = a + (b - a) * uniform01(rng);
  }
  // Spheres in Morton order, so the relaxation sweeps below walk memory as they walk space (random
  // order makes each sweep cache-missing and the set-up super-linear in the element count).
  const std::vector<std::uint32_t> order = morton_order(out.x);
  std::vector<Vec3> x(n);
  std::vector<double> radius(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = out.x[order[k]];
    radius[k] = out.radius[order[k]];
  }
  out.x = std::move(x);
  out.radius = std::move(radius);
  // Grow from 60 % of full size in 20 stages, relaxing at each, then relax at full size for at most
  // 50 more sweeps (or until the largest overlap is below 0.5 % of the contact distance). Near jamming a
  // few pairs keep overlaps of a few per cent; bonds are made stress-free at the packed geometry, so
  // these residual overlaps (docs/model.md §2.1) carry no force.
  const int stages = 20;
  for (int g = 0; g <= stages; ++g) {
    const double scale = 0.6 + 0.4 * g / stages;
    for (int it = 0; it < 4; ++it) relax_overlaps(out.x, out.radius, scale, out.cell, b);
  }
  for (int it = 0; it < 50; ++it)
    if (relax_overlaps(out.x, out.radius, 1.0, out.cell, b) < 5e-3) break;
  return out;
}

double lattice_constant(LatticeType type, double radius) {
  switch (type) {
    case LatticeType::sc: return 2.0 * radius;
    case LatticeType::fcc: return 2.0 * std::sqrt(2.0) * radius;
    case LatticeType::bcc: return 4.0 * radius / std::sqrt(3.0);
  }
  return 0;
}

Packing lattice_packing(LatticeType type, double radius, const std::array<int, 3>& cells) {
  std::vector<Vec3> basis;
  switch (type) {
    case LatticeType::sc: basis = {{0, 0, 0}}; break;
    case LatticeType::fcc: basis = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}; break;
    case LatticeType::bcc: basis = {{0, 0, 0}, {0.5, 0.5, 0.5}}; break;
  }
  const double a = lattice_constant(type, radius);
  Packing out;
  out.cell.periodic = true;
  out.cell.H = Vec3(cells[0] * a, cells[1] * a, cells[2] * a).asDiagonal();
  for (int cz = 0; cz < cells[2]; ++cz)
    for (int cy = 0; cy < cells[1]; ++cy)
      for (int cx = 0; cx < cells[0]; ++cx)
        for (const Vec3& f : basis) {
          // Offset by a quarter cell so no sphere sits exactly on the periodic boundary.
          out.x.push_back(a * (Vec3(cx, cy, cz) + f + Vec3::Constant(0.25)));
          out.radius.push_back(radius);
        }
  return out;
}

namespace {

std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> find_deep_overlap(const std::vector<Vec3>& x,
                                                                     const std::vector<double>& radius) {
  // Pairs closer than half their contact distance are closer than the larger radius, so a grid of cells
  // of edge R_max finds them among the 27 cells around each sphere. The cells are sorted, not
  // allocated as a dense grid, so far-apart spheres cost nothing.
  if (x.empty()) return std::nullopt;
  const double cell = *std::max_element(radius.begin(), radius.end());
  using Key = std::array<std::int64_t, 3>;
  const auto key_of = [&](const Vec3& p) {
    Key k{};
    for (int d = 0; d < 3; ++d)
      k[static_cast<std::size_t>(d)] = static_cast<std::int64_t>(std::clamp(std::floor(p[d] / cell), -0x1p60, 0x1p60));
    return k;
  };
  std::vector<std::pair<Key, std::size_t>> sorted(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sorted[i] = {key_of(x[i]), i};
  std::sort(sorted.begin(), sorted.end());
  std::optional<std::pair<std::size_t, std::size_t>> found;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Key k = key_of(x[i]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Key n{k[0] + dx, k[1] + dy, k[2] + dz};
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::pair<Key, std::size_t>{n, 0});
          for (; it != sorted.end() && it->first == n; ++it) {
            const std::size_t j = it->second;
            if (j <= i) continue;
            const double limit = 0.5 * (radius[i] + radius[j]);
            if ((x[j] - x[i]).squaredNorm() < limit * limit) {
              // The pair whose later sphere comes first in the file, then the earlier one.
              if (!found || j < found->second || (j == found->second && i < found->first)) found = {{i, j}};
            }
          }
        }
  }
  return found;
}

Packing read_packing_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open packing file (key 'packing.file')");
  Packing out;
  std::string line;
  int line_no = 0;
  int col[4] = {0, 1, 2, 3};
  std::vector<int> lines;  // the file line of each sphere, for the overlap error
  bool csv = false, header_seen = false;
  auto fail = [&](const std::string& what) {
    throw InputError(path + ":" + std::to_string(line_no) + ": " + what + " (key 'packing.file')");
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::string norm = line;
    std::replace(norm.begin(), norm.end(), ',', ' ');
    if (!header_seen) {
      header_seen = true;
      if (line.find(',') != std::string::npos && std::isalpha(static_cast<unsigned char>(line[first]))) {
        csv = true;
        std::istringstream hs(norm);
        std::string name;
        int k = 0;
        int found[4] = {-1, -1, -1, -1};
        while (hs >> name) {
          std::transform(name.begin(), name.end(), name.begin(),
                         [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
          if (name == "x") found[0] = k;
          else if (name == "y") found[1] = k;
          else if (name == "z") found[2] = k;
          else if (name == "radius" || name == "r") found[3] = k;
          ++k;
        }
        for (int c = 0; c < 4; ++c) {
          if (found[c] < 0) fail("CSV header must name columns x, y, z and radius");
          col[c] = found[c];
        }
        continue;
      }
    }
    std::vector<std::string> tokens;
    if (csv) {
      // Field by field: an empty field is an error, not a shift of the columns after it.
      for (std::size_t begin = 0;;) {
        const std::size_t comma = std::min(line.find(',', begin), line.size());
        const std::size_t a = line.find_first_not_of(" \t\r", begin);
        if (a >= comma) fail("field " + std::to_string(tokens.size() + 1) + " is empty");
        tokens.push_back(line.substr(a, line.find_last_not_of(" \t\r", comma - 1) + 1 - a));
        if (comma == line.size()) break;
        begin = comma + 1;
      }
    } else {
      std::istringstream ls(norm);
      for (std::string token; ls >> token;) tokens.push_back(token);
    }
    std::vector<double> values;
    for (const std::string& token : tokens) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0') {
        if (!csv && values.size() >= 4) break;  // Yade exports may carry extra columns (clump ids)
        fail("'" + token + "' is not a number");
      }
      values.push_back(v);
    }
    const int need = *std::max_element(col, col + 4) + 1;
    if (static_cast<int>(values.size()) < need)
      fail("expected " + std::to_string(need) + " numbers (x y z r), found " + std::to_string(values.size()));
    static constexpr const char* names[4] = {"x", "y", "z", "radius"};
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(values[static_cast<std::size_t>(col[c])]))
        fail("'" + tokens[static_cast<std::size_t>(col[c])] + "' is not a finite number (" + names[c] + ")");
    const double r = values[static_cast<std::size_t>(col[3])];
    if (!(r > 0)) fail("radius must be positive, found " + format_number(r));
    out.x.emplace_back(values[static_cast<std::size_t>(col[0])], values[static_cast<std::size_t>(col[1])],
                       values[static_cast<std::size_t>(col[2])]);
    out.radius.push_back(r);
    lines.push_back(line_no);
  }
  if (out.x.empty()) throw InputError(path + ": no elements found (key 'packing.file')");
  if (const auto pair = find_deep_overlap(out.x, out.radius)) {
    const auto [a, b] = *pair;
    const double d = (out.x[b] - out.x[a]).norm();
    throw InputError(path + ":" + std::to_string(lines[b]) + ": the sphere overlaps the one of line " +
                     std::to_string(lines[a]) + " by more than half their contact distance (centres " +
                     format_number(d) + " m apart, radii " + format_number(out.radius[a]) + " and " +
                     format_number(out.radius[b]) + " m): coincident or duplicated spheres (key 'packing.file')");
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < out.x.size(); ++i) {
    lo = lo.cwiseMin(out.x[i] - Vec3::Constant(out.radius[i]));
    hi = hi.cwiseMax(out.x[i] + Vec3::Constant(out.radius[i]));
  }
  if (!(hi - lo).allFinite()) throw InputError(path + ": the packing's extent overflows a double (key 'packing.file')");
  for (Vec3& p : out.x) p -= lo;
  out.cell.periodic = false;
  out.cell.H = (hi - lo).asDiagonal();
  return out;
}

}  // namespace demcp
