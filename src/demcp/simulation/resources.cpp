// SPDX-License-Identifier: MIT
#include "demcp/simulation/resources.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "demcp/model/system.hpp"
#include "demcp/packing/packing.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

template <class T>
constexpr std::size_t item(const std::vector<T>&) {
  return sizeof(T);
}

// A value of /proc/self/status or /proc/meminfo ("Key:   123 kB"), in bytes.
std::optional<double> kib_field(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with(key + ":")) continue;
    std::istringstream fields(line.substr(key.size() + 1));
    double kib = 0;
    if (fields >> kib) return kib * 1024.0;
  }
  return std::nullopt;
}

// A value of a "key value" file such as the cgroup's memory.stat (bytes).
std::optional<double> stat_field(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string name;
  double value = 0;
  while (in >> name >> value)
    if (name == key) return value;
  return std::nullopt;
}

std::optional<double> number_in(const std::string& file) {
  std::ifstream in(file);
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Spheres of radius uniform in [a, b] at solid fraction `solid` in `volume`.
double random_count(double volume, double solid, double a, double b) {
  const double mean_r3 = b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a)) : a * a * a;
  return volume * solid / (4.0 / 3.0 * M_PI * mean_r3);
}

// Volume of the specimen: the dog-bone's outline integrated along its axis (midpoint rule, 1 000
// slices, well under 0.1 % off), the cylinder's and the box's in closed form.
double specimen_volume(const SpecimenGeometry& g) {
  switch (g.shape) {
    case SpecimenShape::box:
    case SpecimenShape::periodic: return g.size.prod();
    case SpecimenShape::cylinder: return 0.25 * M_PI * g.gauge_diameter * g.gauge_diameter * g.gauge_length;
    case SpecimenShape::dogbone: break;
  }
  const double length = g.total_length();
  constexpr int slices = 1000;
  double v = 0;
  for (int k = 0; k < slices; ++k) {
    const double r = g.radius_at(-0.5 * length + (k + 0.5) * length / slices);
    v += M_PI * r * r * length / slices;
  }
  return v;
}

}  // namespace

std::size_t bytes_per_element(bool manybody) {
  const Elements e;
  const System s;
  const std::size_t stores = item(e.x) + item(e.x_ref) + item(e.v) + item(e.omega) + item(e.force) +
                             item(e.torque) + item(e.radius) + item(e.inv_mass) + item(e.inv_inertia) +
                             item(e.grain) + item(e.motion) + item(s.adjacency.offset) + item(s.bond_events.element_stamp);
  return stores + (manybody ? item(s.manybody.pre) + item(s.manybody.omega) : 0);
}

std::size_t bytes_per_bond(bool manybody) {
  const Bonds b;
  const System s;
  const std::size_t stores = item(b.i) + item(b.j) + item(b.image) + item(b.gap0) + item(b.kn) + item(b.ks) +
                             item(b.tensile_strength) + item(b.shear_strength) + item(b.rest_length) +
                             item(b.branch_prev) + item(b.fs) + item(b.mt) + item(b.mb) + item(b.slip) +
                             item(b.times_reformed) + item(b.state) + item(b.force_j) + item(b.torque_i) +
                             item(b.failing) + item(b.ref_branch) + 2 * item(s.adjacency.entries) + item(s.bond_events.visit_stamp);
  // The many-body term keeps three vectors and a slot per bond end.
  const std::size_t term =
      2 * (item(s.manybody.X_active) + item(s.manybody.x) + item(s.manybody.f) + item(s.manybody.slot));
  return stores + (manybody ? term : 0);
}

double bonds_per_element(const std::string& packing_type, double g) {
  // Lattices: neighbour shells at distance d/(2R) of 1, √2, √3 (sc), 1, √2 (fcc, in units of the
  // nearest distance 2R), 1, 2/√3, 2√2/√3 (bcc); a shell is bonded when its gap d − 2R is <= g_b R.
  const auto shells = [&](std::initializer_list<std::pair<double, int>> list) {
    int z = 0;
    for (const auto& [ratio, count] : list)
      if (2.0 * (ratio - 1.0) <= g * (1.0 + 1e-9)) z += count;
    return 0.5 * z;
  };
  if (packing_type == "sc") return shells({{1.0, 6}, {std::sqrt(2.0), 12}, {std::sqrt(3.0), 8}});
  if (packing_type == "fcc") return shells({{1.0, 12}, {std::sqrt(2.0), 6}, {std::sqrt(3.0), 24}});
  if (packing_type == "bcc")
    return shells({{1.0, 8}, {2.0 / std::sqrt(3.0), 6}, {2.0 * std::sqrt(2.0) / std::sqrt(3.0), 12}});
  static constexpr std::array<std::pair<double, double>, 4> measured{{{0.0, 2.7}, {0.1, 3.9}, {0.3, 4.66}, {0.6, 5.72}}};
  if (g >= measured.back().first) {
    const double grow = (1.0 + 0.5 * g) / (1.0 + 0.5 * measured.back().first);
    return measured.back().second * grow * grow * grow;
  }
  std::size_t k = 1;
  while (measured[k].first < g) ++k;
  const auto [g0, z0] = measured[k - 1];
  const auto [g1, z1] = measured[k];
  return z0 + (z1 - z0) * (g - g0) / (g1 - g0);
}

MemoryEstimate estimate_memory(const Config& c, const SpecimenGeometry& geometry, double file_elements) {
  const std::string type = c.get_string("packing.type");
  const bool periodic = geometry.shape == SpecimenShape::periodic;
  const double r_min = c.get_real("packing.radius_min"), r_max = c.get_real("packing.radius_max");
  const double v_specimen = specimen_volume(geometry);
  MemoryEstimate m;
  if (type == "random") {
    const Vec3 box = random_packing_box(geometry, std::max(r_min, r_max));
    const double solid = 1.0 - c.get_real("packing.porosity");
    m.packing_elements = random_count(box.prod(), solid, r_min, std::max(r_min, r_max));
    m.elements = periodic ? m.packing_elements : random_count(v_specimen, solid, r_min, std::max(r_min, r_max));
  } else if (type == "file") {
    m.packing_elements = m.elements = file_elements;
  } else {
    const LatticeType lt = type == "sc" ? LatticeType::sc : type == "bcc" ? LatticeType::bcc : LatticeType::fcc;
    const double basis = type == "sc" ? 1 : type == "bcc" ? 2 : 4;
    const double a = lattice_constant(lt, r_max);
    const auto& cells = c.get_real_list("packing.lattice_cells");
    double n_cells = 1;
    const Vec3 box = geometry.bounding_box() + Vec3::Constant(2.0 * a);
    for (int k = 0; k < 3; ++k) n_cells *= periodic ? std::round(cells[static_cast<std::size_t>(k)]) : std::ceil(box[k] / a);
    m.packing_elements = basis * n_cells;
    m.elements = periodic ? m.packing_elements : basis * v_specimen / (a * a * a);
  }
  return estimate_memory(m.packing_elements, m.elements, bonds_per_element(type, c.get_real("bonds.gap_tolerance")),
                         c.get_string("manybody.type") != "none", c.get_bool("bonds.rewiring"));
}

MemoryEstimate estimate_memory(double packing_elements, double elements, double bonds_per_element, bool manybody,
                               bool rewiring) {
  MemoryEstimate m{packing_elements, elements, elements * bonds_per_element, 0};
  // Bond arrays are reserved a quarter larger when rewiring may append bonds (bonds/network.cpp).
  const double reserve = rewiring ? 1.25 : 1.0;
  // The packing stage holds positions and radii twice (generated, Morton-sorted copy) and the pair
  // grid's three indices per sphere; the System stage its stores and the bond candidates.
  const double packing_bytes = 2.0 * (sizeof(Vec3) + sizeof(double)) + 3.0 * sizeof(std::uint32_t);
  const double system_bytes = m.elements * static_cast<double>(bytes_per_element(manybody)) +
                              m.bonds * (reserve * static_cast<double>(bytes_per_bond(manybody)) +
                                         static_cast<double>(sizeof(PairCandidate)));
  m.bytes = std::max(m.packing_elements * packing_bytes, system_bytes);
  return m;
}

std::optional<double> available_memory_bytes(const std::string& root) {
  std::optional<double> least = kib_field(root + "/proc/meminfo", "MemAvailable");
  const auto consider = [&](std::optional<double> v) {
    if (v && (!least || *v < *least)) least = std::max(0.0, *v);
  };
  if (const auto limit = number_in(root + "/sys/fs/cgroup/memory.max")) {
    // What the cgroup holds less its page cache, which the kernel reclaims before it kills.
    consider(*limit - stat_field(root + "/sys/fs/cgroup/memory.stat", "anon")
                          .value_or(number_in(root + "/sys/fs/cgroup/memory.current").value_or(0.0)));
  }
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    consider(static_cast<double>(as.rlim_cur) - kib_field(root + "/proc/self/status", "VmSize").value_or(0.0));
  }
  return least;
}

void require_memory(const MemoryEstimate& e, std::optional<double> available, const std::string& what) {
  if (!available || e.bytes <= *available) return;
  constexpr double gib = 1024.0 * 1024.0 * 1024.0;
  throw InputError(fmt::format(
      "{}: the assembly needs about {:.3g} GiB ({:.3g} elements{}, {:.3g} bonds) but {:.3g} GiB of memory is "
      "available; make the specimen smaller or the elements larger",
      what, e.bytes / gib, e.elements,
      e.packing_elements > e.elements * 1.01 ? fmt::format(" carved from {:.3g}", e.packing_elements) : "", e.bonds,
      *available / gib));
}

Vec3 random_packing_box(const SpecimenGeometry& geometry, double r_max) {
  if (geometry.shape == SpecimenShape::periodic) return geometry.size;
  // The specimen with 2 R_max on each side, and at least the 3 contact distances 6 R_max that the
  // packing's own pair search needs (a smaller box ended in an internal error).
  return (geometry.bounding_box() + Vec3::Constant(4.0 * r_max)).cwiseMax(Vec3::Constant(6.0 * r_max * (1.0 + 1e-9)));
}

double min_periodic_edge(const Config& c) {
  const double r_max = std::max(c.get_real("packing.radius_max"), c.get_real("packing.radius_min"));
  double cutoff = 2.0 * r_max * (1.0 + 0.5 * c.get_real("bonds.gap_tolerance"));
  if (c.get_bool("contact.enabled")) cutoff = std::max(cutoff, 2.0 * r_max + 0.2 * c.get_real("packing.radius_min"));
  return 3.0 * cutoff * (1.0 + 1e-9);
}

}  // namespace demcp
