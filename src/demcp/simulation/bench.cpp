// SPDX-License-Identifier: MIT
#include "demcp/simulation/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include <fmt/format.h>

#include "demcp/backend/backend.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/bonds/network.hpp"
#include "demcp/dynamics/step.hpp"
#include "demcp/neighbor/pair_search.hpp"
#include "demcp/packing/packing.hpp"
#include "demcp/packing/specimen.hpp"
#include "demcp/simulation/assembly.hpp"
#include "demcp/simulation/resources.hpp"


namespace demcp {

namespace {

constexpr double kRadiusMin = 1.5e-4, kRadiusMax = 2.5e-4;  // (m)
constexpr double kPorosity = 0.36;
constexpr double kGripVelocity = 1.0;  // (m/s)

template <class T>
std::size_t held(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BenchProblem make_bench_problem(std::size_t elements, std::uint64_t seed, bool manybody) {
  // Box edge for `elements` spheres at the target porosity, plus r_max on each side that carving
  // removes, so the specimen (not the packing) holds about the requested count.
  const double a = kRadiusMin, b = kRadiusMax;
  const double mean_volume = 4.0 / 3.0 * M_PI * (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
  const double edge = std::cbrt(static_cast<double>(elements) * mean_volume / (1.0 - kPorosity));
  const double packed = static_cast<double>(elements) * std::pow(1.0 + 2.0 * b / edge, 3);
  require_memory(estimate_memory(packed, static_cast<double>(elements), bonds_per_element("random", BondModel{}.gap_tolerance),
                                 manybody, false),
                 available_memory_bytes(), "--elements");
  RandomPackingParams pp;
  pp.box = Vec3::Constant(edge + 2.0 * b);
  pp.radius_min = a;
  pp.radius_max = b;
  pp.porosity = kPorosity;
  pp.seed = seed;
  const Packing packing = random_packing(pp);

  SpecimenGeometry geometry;
  geometry.shape = SpecimenShape::box;
  geometry.size = pp.box - Vec3::Constant(2.0 * b);
  const Packing specimen = carve(packing, geometry);

  BenchProblem p;
  System& s = p.system;
  Elements& e = s.elements;
  e.resize(specimen.x.size());
  // Morton order, as the assembly does: bond partners are then close in memory.
  const std::vector<std::uint32_t> order = morton_order(specimen.x);
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double r = specimen.radius[order[k]];
    const double mass = s.model.density * 4.0 / 3.0 * M_PI * r * r * r;
    e.x[k] = specimen.x[order[k]];
    e.radius[k] = r;
    e.inv_mass[k] = 1.0 / mass;
    e.inv_inertia[k] = 1.0 / (0.4 * mass * r * r);
  }
  s.model.damping.local = 0.7;
  create_bond_network(s);
  remove_floaters(s, 3);
  e.x_ref = e.x;
  if (manybody) {
    s.model.manybody.type = ManyBodyType::local_strain;
    s.model.manybody.dC11 = 17.6e9;
    s.model.manybody.dC12 = 46.0e9;
    s.model.manybody.dC44 = 0.0;
  }
  backend::refresh_manybody(s);
  s.dt = 0.5 * critical_timestep(s);
  p.rig = setup_tensile(s, geometry, kGripVelocity, 2.0 * b);
  evaluate_forces(s, false);
  return p;
}

std::size_t system_bytes(const System& s) {
  const Elements& e = s.elements;
  const Bonds& B = s.bonds;
  return held(e.x) + held(e.x_ref) + held(e.v) + held(e.omega) + held(e.force) + held(e.torque) +
         held(e.radius) + held(e.inv_mass) + held(e.inv_inertia) + held(e.grain) + held(e.motion) +
         held(B.i) + held(B.j) + held(B.image) + held(B.gap0) + held(B.kn) + held(B.ks) +
         held(B.tensile_strength) + held(B.shear_strength) + held(B.rest_length) + held(B.ref_branch) +
         held(B.branch_prev) + held(B.fs) + held(B.mt) + held(B.mb) + held(B.slip) + held(B.times_reformed) +
         held(B.state) + held(B.force_j) + held(B.torque_i) + held(B.failing) +
         held(s.adjacency.offset) + held(s.adjacency.entries) + held(s.bond_events.flagged) + held(s.bond_events.visit_stamp) +
         held(s.bond_events.element_stamp) + held(s.bond_events.walk) + held(s.manybody.X_active) +
         held(s.manybody.x) + held(s.manybody.f) + held(s.manybody.slot) + held(s.manybody.pre) +
         held(s.manybody.omega) + held(s.manybody.dC);
}

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The slip step timed in the plastic range of a pull, with the parameter table's plasticity.* law
// (the system's model holds it): the problem is first pulled to 0.1 % grip strain (bonds model), then
// the slip copy's resistance, ξ₀ = ξ∞ (no hardening), is set to the median over its elements of their
// largest resolved shear stress, so that about half of them flow at once and the rest come to yield
// as the pull goes on (timing the stage at a resistance far below the stresses would time its
// far-over-stressed regime, which no run stays in). Then ten alternating rounds of steps/10 bonds
// steps and steps/10 slip steps, and the ratio of the medians of their per-step times.
double slip_cost_ratio(const BenchProblem& bonds_problem, int steps) {
  BenchProblem a = bonds_problem;
  const double grip_rate = 2 * a.rig.velocity / a.rig.grip_gap0;
  const auto preload = static_cast<int>(std::ceil(1e-3 / (grip_rate * a.system.dt)));
  for (int k = 0; k < preload; ++k) {
    drive_grips(a.system, a.rig);
    step(a.system, false);
  }
  BenchProblem b = a;
  SlipModel& m = b.system.model.plasticity;
  m.enabled = true;
  m.law.crss = 1e300;  // a first stage with no slip gives the element stresses
  m.law.reference_rate = grip_rate;
  backend::setup_slip(b.system);
  backend::slip_stage(b.system);
  std::vector<double> largest;
  for (std::size_t e = 0; e < b.system.elements.size(); ++e)
    largest.push_back((b.system.slip.basis.transpose() * mandel(b.system.slip.stress[e])).cwiseAbs().maxCoeff());
  m.law.crss = m.law.saturation_crss = median(largest);
  for (auto& xi : b.system.slip_state.crss) xi.setConstant(m.law.crss);
  const int per_round = std::max(1, steps / 10);
  std::vector<double> bonds_s, slip_s;
  for (int round = 0; round < 10; ++round)
    for (BenchProblem* p : {&a, &b}) {
      const auto t = std::chrono::steady_clock::now();
      for (int k = 0; k < per_round; ++k) {
        drive_grips(p->system, p->rig);
        step(p->system, false);
      }
      (p == &a ? bonds_s : slip_s).push_back(seconds_since(t) / per_round);
    }
  return median(slip_s) / median(bonds_s);
}

}  // namespace

BenchResult run_bench(const BenchOptions& opts) {
  threads::configure_threads(opts.threads);
  const auto t0 = std::chrono::steady_clock::now();
  BenchProblem p = make_bench_problem(opts.elements, opts.seed, opts.manybody);
  const double setup_s = seconds_since(t0);

  System& s = p.system;
  const int team = threads::configure_threads(opts.threads, s.elements.size());
  const auto t1 = std::chrono::steady_clock::now();
  // The run loop's work per step (simulation/tensile_run.cpp) on a step that records nothing.
  for (int k = 0; k < opts.steps; ++k) {
    drive_grips(s, p.rig);
    step(s, false);
  }
  const double wall_s = seconds_since(t1);

  BenchResult r{};
  if (opts.slip) r.slip_cost_ratio = slip_cost_ratio(p, opts.steps);
  r.elements = s.elements.size();
  r.bonds = s.bonds.size();
  r.steps = opts.steps;
  r.threads = team;
  r.wall_s = wall_s;
  r.particle_steps_per_s = static_cast<double>(r.elements) * opts.steps / std::max(wall_s, 1e-12);
  r.bytes_per_element = static_cast<double>(system_bytes(s)) / static_cast<double>(std::max<std::size_t>(r.elements, 1));
  r.setup_s = setup_s;
  r.manybody = opts.manybody;
  return r;
}

std::string bench_json(const BenchResult& r) {
  const nlohmann::json j = {{"particle_steps_per_s", r.particle_steps_per_s},
                            {"elements", r.elements},
                            {"bonds", r.bonds},
                            {"steps", r.steps},
                            {"threads", r.threads},
                            {"wall_s", r.wall_s},
                            {"bytes_per_element", r.bytes_per_element},
                            {"setup_s", r.setup_s},
                            {"manybody", r.manybody}};
  nlohmann::json out = j;
  if (r.slip_cost_ratio > 0) out["slip_cost_ratio"] = r.slip_cost_ratio;
  return out.dump();
}

std::string bench_text(const BenchResult& r) {
  std::ostringstream out;
  out << fmt::format("elements={} bonds={} bonds_per_element={:.3f}\n", r.elements, r.bonds,
                     static_cast<double>(r.bonds) / static_cast<double>(std::max<std::size_t>(r.elements, 1)));
  out << fmt::format("steps={} threads={} manybody={} setup_s={:.3f} wall_s={:.4f}\n", r.steps, r.threads,
                     r.manybody ? "local_strain" : "none", r.setup_s, r.wall_s);
  out << fmt::format("bytes_per_element={:.1f}\n", r.bytes_per_element);
  out << fmt::format("particle_steps_per_s={:.6g}", r.particle_steps_per_s);
  if (r.slip_cost_ratio > 0)
    out << fmt::format("\nslip_cost_ratio={:.3f} (median slip step over median bonds step, interleaved)", r.slip_cost_ratio);
  return out.str();
}

}  // namespace demcp
