// SPDX-License-Identifier: MIT
#include "demcp/simulation/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "demcp/backend/backend.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/crystal/grains.hpp"
#include "demcp/crystal/orientation.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/loading/elastic_probe.hpp"
#include "demcp/neighbor/pair_search.hpp"
#include "demcp/packing/packing.hpp"
#include "demcp/simulation/resources.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

LatticeType lattice_type(const std::string& name) {
  if (name == "sc") return LatticeType::sc;
  if (name == "bcc") return LatticeType::bcc;
  return LatticeType::fcc;
}

// Reorders a packing along a Morton curve so neighbours in space are neighbours in memory.
void sort_spatially(Packing& p) {
  const std::vector<std::uint32_t> order = morton_order(p.x);
  Packing sorted;
  sorted.cell = p.cell;
  sorted.x.reserve(p.x.size());
  sorted.radius.reserve(p.x.size());
  for (std::uint32_t k : order) {
    sorted.x.push_back(p.x[k]);
    sorted.radius.push_back(p.radius[k]);
  }
  p = std::move(sorted);
}

// A path key names a regular file when it is set: a folder or a device (/dev/zero) reads as nothing
// or never ends.
void require_regular_file(const Config& c, const std::string& key) {
  const std::string path = resolve_path(c, key);
  if (path.empty()) return;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return;  // the reader names a missing file itself
  c.require(!std::filesystem::is_directory(status), key, fmt::format("'{}' is a folder; allowed: a file", path));
  c.require(std::filesystem::is_regular_file(status), key,
            fmt::format("'{}' is not a regular file (a device or a pipe?); allowed: a file", path));
}

// The pair searches need a periodic cell at least three cutoffs wide along each edge.
void require_periodic_cell_size(const Config& c, const std::string& type) {
  const double min_edge = min_periodic_edge(c);
  const std::string why = fmt::format(
      "the pair search needs each edge of the periodic cell >= {:g} m, three bonding cutoffs 2 R_max (1 + g_b/2) "
      "with packing.radius_max {:g} m and bonds.gap_tolerance {:g}",
      min_edge, c.get_real("packing.radius_max"), c.get_real("bonds.gap_tolerance"));
  if (type == "random") {
    const auto& size = c.get_real_list("specimen.size");
    const double shortest = *std::min_element(size.begin(), size.end());
    c.require(shortest >= min_edge, "specimen.size",
              fmt::format("an edge of {:g} m is too short: {}", shortest, why));
  } else if (type != "file") {
    const auto& cells = c.get_real_list("packing.lattice_cells");
    const double a = lattice_constant(lattice_type(type), c.get_real("packing.radius_max"));
    const double shortest = std::round(*std::min_element(cells.begin(), cells.end())) * a;
    c.require(shortest >= min_edge, "packing.lattice_cells",
              fmt::format("{} cells of {:g} m make an edge of {:g} m, too short: {}; allowed: at least {:g} cells",
                          std::lround(shortest / a), a, shortest, why, std::ceil(min_edge / a)));
  }
}

}  // namespace

Model model_from_config(const Config& c) {
  Model m;
  BondModel& b = m.bond;
  b.modulus = c.get_real("bonds.modulus");
  b.stiffness_ratio = c.get_real("bonds.stiffness_ratio");
  b.radius_multiplier = c.get_real("bonds.radius_multiplier");
  b.moment_factor = c.get_real("bonds.moment_factor");
  b.moment_contribution = c.get_real("bonds.moment_contribution");
  b.tensile_strength = c.get_real("bonds.tensile_strength");
  b.shear_strength = c.get_real("bonds.shear_strength");
  b.rules.break_in_tension = c.get_bool("bonds.break_in_tension");
  b.rules.break_in_shear = c.get_bool("bonds.break_in_shear");
  b.rules.tan_friction = friction_coefficient(c.get_real("bonds.friction_angle_deg"));
  b.reform = c.get_bool("bonds.reform");
  b.reform_limit = c.get_real("bonds.reform_limit");
  b.gap_tolerance = c.get_real("bonds.gap_tolerance");
  b.rewiring = c.get_bool("bonds.rewiring");
  b.rewiring_interval = static_cast<int>(c.get_int("bonds.rewiring_interval"));
  HardeningModel& h = m.hardening;
  h.scheme = hardening_scheme(c.get_string("hardening.scheme"));
  h.self_increment = c.get_real("hardening.self_increment");
  h.neighbour_increment = c.get_real("hardening.neighbour_increment");
  h.alpha = c.get_real("hardening.alpha");
  h.h0 = c.get_real("hardening.h0");
  h.cutoff = c.get_real("hardening.cutoff");
  h.saturation_strength = c.get_real("hardening.saturation_strength");
  m.damping.local = c.get_real("dynamics.damping");
  m.damping.viscous = c.get_real("dynamics.viscous_damping");
  m.contact.enabled = c.get_bool("contact.enabled");
  ManyBodyModel& mb = m.manybody;
  mb.type = manybody_type(c.get_string("manybody.type"));
  mb.K_v = c.get_real("manybody.K_v");
  mb.dC11 = c.get_real("manybody.dC11");
  mb.dC12 = c.get_real("manybody.dC12");
  mb.dC44 = c.get_real("manybody.dC44");
  c.require(mb.type == ManyBodyType::local_strain || (mb.dC11 == 0 && mb.dC12 == 0 && mb.dC44 == 0),
            "manybody.dC11", "the cubic ΔC is used only by manybody.type local_strain; set it or leave ΔC at 0");
  mb.solid_fraction = bulk_solid_fraction(c.get_string("packing.type"), c.get_real("packing.porosity"));
  m.contact.modulus = c.get_real("contact.modulus");
  m.normal_law = direction_law_from_config(c, "anisotropy.normal");
  m.shear_law = direction_law_from_config(c, "anisotropy.shear");
  m.boundary_bonds = Model::boundary_bonds_rule(c.get_string("grains.boundary_bonds"));
  m.density = c.get_real("material.density");
  return m;
}

SpecimenGeometry geometry_from_config(const Config& c) {
  SpecimenGeometry g;
  const std::string shape = c.get_string("specimen.shape");
  g.shape = shape == "cylinder"   ? SpecimenShape::cylinder
            : shape == "box"      ? SpecimenShape::box
            : shape == "periodic" ? SpecimenShape::periodic
                                  : SpecimenShape::dogbone;
  const double d = c.get_real("specimen.gauge_diameter");
  auto or_default = [&](const char* key, double fallback) {
    const double v = c.get_real(key);
    return v > 0 ? v : fallback;
  };
  g.gauge_diameter = d;
  g.gauge_length = or_default("specimen.gauge_length", 4.0 * d);
  g.fillet_radius = or_default("specimen.fillet_radius", d);
  g.grip_diameter = or_default("specimen.grip_diameter", 1.5 * d);
  g.grip_length = or_default("specimen.grip_length", d);
  const auto& size = c.get_real_list("specimen.size");
  g.size = Vec3(size[0], size[1], size[2]);
  if (g.shape == SpecimenShape::dogbone)
    c.require(g.grip_diameter > g.gauge_diameter, "specimen.grip_diameter",
              "must be larger than specimen.gauge_diameter for a dog-bone");
  return g;
}

std::string resolve_path(const Config& c, const std::string& key) {
  const std::string value = c.get_string(key);
  if (value.empty() || std::filesystem::path(value).is_absolute()) return value;
  const Origin& o = c.origin(key);
  if (o.line == 0) return value;  // --set or default: relative to the working directory
  return (std::filesystem::path(o.source).parent_path() / value).lexically_normal().string();
}

int remove_floaters(System& s, int min_bonds) {
  int removed_total = 0;
  for (;;) {
    const std::vector<int> z = coordination(s);
    std::vector<std::uint32_t> keep;
    for (std::uint32_t e = 0; e < s.elements.size(); ++e)
      if (z[e] >= min_bonds) keep.push_back(e);
    const int removed = static_cast<int>(s.elements.size() - keep.size());
    if (removed == 0) break;
    removed_total += removed;
    Elements kept;
    kept.resize(keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) {
      const std::uint32_t e = keep[k];
      kept.x[k] = s.elements.x[e];
      kept.radius[k] = s.elements.radius[e];
      kept.inv_mass[k] = s.elements.inv_mass[e];
      kept.inv_inertia[k] = s.elements.inv_inertia[e];
      kept.grain[k] = s.elements.grain[e];
    }
    s.elements = std::move(kept);
    create_bond_network(s);
  }
  return removed_total;
}

Assembly build_assembly(const Config& c) {
  Assembly a;
  a.geometry = geometry_from_config(c);
  System& s = a.system;
  s.model = model_from_config(c);
  const std::string type = c.get_string("packing.type");
  const double r_min = c.get_real("packing.radius_min"), r_max = c.get_real("packing.radius_max");
  c.require(r_max >= r_min, "packing.radius_max", "must be >= packing.radius_min");
  const auto seed = static_cast<std::uint64_t>(c.get_int("seed"));
  const bool periodic = a.geometry.shape == SpecimenShape::periodic;
  for (const char* key : {"packing.file", "grains.tess_file", "grains.orientation_file", "output.reference_curve"})
    require_regular_file(c, key);
  if (periodic) require_periodic_cell_size(c, type);
  const std::string size_keys = type == "random" ? "keys 'specimen.*' with 'packing.radius_min' and 'packing.radius_max'"
                                : type == "file" ? "key 'packing.file'"
                                                 : "keys 'specimen.*' or 'packing.lattice_cells' with 'packing.radius_max'";
  if (type != "file") require_memory(estimate_memory(c, a.geometry), available_memory_bytes(), size_keys);

  Packing packing;
  if (type == "random") {
    RandomPackingParams p;
    p.radius_min = r_min;
    p.radius_max = r_max;
    p.porosity = c.get_real("packing.porosity");
    p.seed = seed;
    p.box = random_packing_box(a.geometry, r_max);
    packing = random_packing(p);
  } else if (type == "file") {
    c.require(!c.get_string("packing.file").empty(), "packing.file", "must name a file when packing.type is file");
    c.require(!periodic, "specimen.shape", "a packing read from a file is not periodic; use box, cylinder or dogbone");
    packing = read_packing_file(resolve_path(c, "packing.file"));
    require_memory(estimate_memory(c, a.geometry, static_cast<double>(packing.x.size())), available_memory_bytes(),
                   size_keys);
  } else {
    const auto& cells = c.get_real_list("packing.lattice_cells");
    const LatticeType lt = lattice_type(type);
    std::array<int, 3> n{};
    const double lc = lattice_constant(lt, r_max);
    const Vec3 box = a.geometry.bounding_box() + Vec3::Constant(2.0 * lc);
    for (std::size_t k = 0; k < 3; ++k)
      n[k] = periodic ? static_cast<int>(std::lround(cells[k])) : static_cast<int>(std::ceil(box[static_cast<int>(k)] / lc));
    packing = lattice_packing(lt, r_max, n);
  }
  if (!periodic) packing = carve(packing, a.geometry);
  if (packing.x.empty())
    throw InputError("key 'specimen.shape': the specimen contains no elements; check its size against the radii");
  sort_spatially(packing);

  s.cell = periodic ? packing.cell : Cell{};
  Elements& e = s.elements;
  e.resize(packing.x.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double r = packing.radius[k];
    const double mass = s.model.density * 4.0 / 3.0 * M_PI * r * r * r;
    e.x[k] = packing.x[k];
    e.radius[k] = r;
    e.inv_mass[k] = 1.0 / mass;
    e.inv_inertia[k] = 1.0 / (0.4 * mass * r * r);
  }

  // Grains: Voronoi cells of random seeds, or of a Neper tessellation's seeds (docs/model.md §2.3).
  const std::string tess = resolve_path(c, "grains.tess_file");
  std::vector<Vec3> seeds;
  std::vector<double> weights;
  std::vector<Quat> orientations;
  if (!tess.empty()) {
    const Tessellation t = read_neper_tess(tess);
    seeds = t.seeds;
    weights = t.weights;
    orientations = t.orientations;
  } else {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& p : e.x) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const auto elements = static_cast<double>(e.size());
    double count = static_cast<double>(c.get_int("grains.count"));
    c.require(count <= elements, "grains.count",
              fmt::format("{:g} grains for {:g} elements; allowed: at most one grain per element", count, elements));
    if (const double size = c.get_real("grains.mean_size"); size > 0) {
      if (c.is_set_by_user("grains.count"))
        throw InputError("keys 'grains.count' and 'grains.mean_size': give one of them, not both");
      // Seeds are uniform in the bounding box, so a grain's mean volume is the box's over the count.
      const double grain_volume = M_PI / 6.0 * size * size * size;
      count = std::max(1.0, std::round((hi - lo).prod() / grain_volume));
      c.require(count <= elements, "grains.mean_size",
                fmt::format("{:g} m makes {:g} grains for {:g} elements; allowed: at most one grain per element",
                            size, count, elements));
    }
    seeds = count > 1 ? random_grain_seeds(static_cast<int>(count), lo, hi, seed) : std::vector<Vec3>{Vec3::Zero()};
    const std::string how = c.get_string("grains.orientation");
    if (how == "file") {
      const std::string file = resolve_path(c, "grains.orientation_file");
      if (file.empty()) throw InputError("key 'grains.orientation_file': grains.orientation is file, but no file is given");
      orientations = read_orientation_file(file);
      if (orientations.size() != seeds.size())
        throw InputError(fmt::format("{}: {} orientations for {} grains (key 'grains.orientation_file')", file,
                                     orientations.size(), seeds.size()));
    } else {
      const auto& eu = c.get_real_list("grains.euler_deg");
      const Quat fixed = quat_from_bunge(eu[0] * M_PI / 180, eu[1] * M_PI / 180, eu[2] * M_PI / 180);
      for (std::size_t g = 0; g < seeds.size(); ++g)
        orientations.push_back(how == "fixed" ? fixed : random_orientation(seed, g));
    }
  }
  if (seeds.size() > 1) {
    const std::vector<int> grain = assign_grains(e.x, seeds, weights);
    for (std::size_t k = 0; k < e.size(); ++k) e.grain[k] = grain[k];
  }
  s.model.grain_g.clear();
  for (const Quat& q : orientations) s.model.grain_g.push_back(sample_to_crystal(q));

  create_bond_network(s);
  if (!periodic) a.floaters_removed = remove_floaters(s, 3);
  if (s.bonds.size() == 0)
    throw InputError("key 'bonds.gap_tolerance': no bonds were formed; increase it or check the packing");
  for (std::size_t k = 0; k < e.size(); ++k) e.x_ref[k] = e.x[k];
  backend::refresh_manybody(s);  // reference vectors of the many-body term: the assembled geometry
  a.critical_dt = critical_timestep(s);
  const double dt_user = c.get_real("dynamics.timestep");
  const double safety = c.get_real("dynamics.safety_factor");
  if (c.get_bool("dynamics.density_scaling")) {
    const double target = c.get_real("dynamics.target_timestep");
    c.require(target > 0, "dynamics.target_timestep", "must be > 0 when dynamics.density_scaling is on");
    // Heavier elements where needed so each one's own critical step is
    // target/safety (docs/derivations.md §6).
    scale_inertia_to_timestep(s, target, safety);
    a.critical_dt = critical_timestep(s);
    s.dt = initial_timestep(c, a.critical_dt);
  } else {
    a.timestep_above_critical = dt_user > a.critical_dt;
    c.require(!a.timestep_above_critical || c.get_bool("dynamics.allow_unstable_timestep"), "dynamics.timestep",
              fmt::format("{:g} s is above the critical time step {:g} s; the run would blow up (set "
                          "dynamics.allow_unstable_timestep: true to run it anyway)",
                          dt_user, a.critical_dt));
    s.dt = initial_timestep(c, a.critical_dt);
  }
  s.dt_fraction = a.timestep_above_critical ? 0.0 : s.dt / a.critical_dt;
  return a;
}

double initial_timestep(const Config& c, double critical_dt) {
  if (c.get_bool("dynamics.density_scaling")) return c.get_real("dynamics.target_timestep");
  const double dt_user = c.get_real("dynamics.timestep");
  return dt_user > 0 ? dt_user : c.get_real("dynamics.safety_factor") * critical_dt;
}

}  // namespace demcp
