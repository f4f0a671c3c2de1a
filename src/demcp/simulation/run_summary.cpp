// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_summary.hpp"

#include <vector>
#include <fmt/format.h>

#include "demcp/io/json_summary.hpp"
#include "demcp/simulation/assembly.hpp"

namespace demcp {

std::optional<std::string> timestep_lowered_note(const Config& config, const System& s, const RunState& st) {
  const double dt0 = initial_timestep(config, st.critical_dt);
  if (!(s.dt < dt0)) return std::nullopt;
  return fmt::format("the time step was lowered from {:g} s to {:g} s: bonds created by rewiring "
                     "stiffened elements beyond the initial critical step",
                     dt0, s.dt);
}

nlohmann::json run_summary(const SummaryInputs& in) {
  const System& s = in.s;
  const RunState& st = in.st;
  const CurveMetrics& m = in.metrics;
  nlohmann::json j;
  j["n_elements"] = s.elements.size();
  j["n_bonds"] = s.bonds.size();
  j["n_grains"] = s.model.grain_g.size();
  j["steps"] = s.step;
  j["dt_s"] = s.dt;
  j["wall_s"] = in.wall_s;
  j["loop_wall_s"] = in.loop_wall_s;
  j["threads"] = in.threads;
  j["particle_steps_per_s"] = in.steps_per_s * static_cast<double>(s.elements.size());
  j["youngs_modulus_Pa"] = json_number_or_null(m.youngs_modulus);
  j["yield_stress_0p2_Pa"] = m.yield_stress ? nlohmann::json(*m.yield_stress) : nlohmann::json(nullptr);
  j["ultimate_stress_Pa"] = json_number_or_null(m.ultimate_stress);
  j["strain_at_ultimate"] = json_number_or_null(m.strain_at_ultimate);
  // A drop the run did not stop at (below the floor, or in a last record off the schedule) is no fracture.
  j["strain_at_fracture"] =
      in.fractured && m.strain_at_fracture ? nlohmann::json(*m.strain_at_fracture) : nlohmann::json(nullptr);
  j["fractured"] = in.fractured;
  j["stop_reason"] = stop_reason_name(in.stop);
  j["final_strain"] = in.curve.back().strain;
  j["bonds_broken_tension"] = s.counters.broken_tension;
  j["bonds_broken_shear"] = s.counters.broken_shear;
  j["bonds_reformed"] = s.counters.reformed;
  j["bonds_failed_permanently"] = s.counters.failed_permanently;
  j["bonds_created"] = s.counters.created;
  j["gauge_area_m2"] = st.rig.area;
  j["floaters_removed"] = st.floaters_removed;
  j["critical_dt_s"] = st.critical_dt;
  j["timestep_above_critical"] = s.dt > st.critical_dt;
  j["dt_initial_s"] = initial_timestep(in.config, st.critical_dt);
  if (!in.config.get_real_list("loading.unload_at").empty()) {
    std::vector<double> strain, stress;
    for (const StressStrainRow& r : in.curve) {
      strain.push_back(r.strain);
      stress.push_back(r.stress_Pa);
    }
    nlohmann::json moduli = nlohmann::json::array();
    for (double e : st.unloading.moduli(strain, stress)) moduli.push_back(json_number_or_null(e));
    j["unloading_moduli_Pa"] = moduli;
  }
  in.checks.add_to_summary(j);
  if (const auto note = timestep_lowered_note(in.config, s, st)) j["warnings"].push_back(*note);
  return j;
}

}  // namespace demcp
