// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_state.hpp"

#include "demcp/simulation/tensile_run.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

namespace {

// The checkpoint's run state: the run checks' JSON with the CSV digest, whether the test is complete,
// and the unload-reload state.
std::string run_state_json(const RunChecks& checks, const RunState& st) {
  nlohmann::json j = nlohmann::json::parse(checks.save());
  j["csv_digest"] = st.csv_digest.value();
  j["finished"] = st.finished ? nlohmann::json(stop_reason_name(*st.finished)) : nlohmann::json(nullptr);
  // Only once the grips have turned (by unload-reload or a caller): before that the defaults are the
  // state, and the checkpoint stays as it was before grip turns existed.
  const GripTurn& t = st.rig.turn;
  const bool turned = t.since != 0 || t.from != 1 || t.to != 1;
  if (turned || !st.unloading.branches().empty()) {
    j["grip_turn"] = {t.since, t.from, t.to};
    j["unloading"] = st.unloading.save();
  }
  return j.dump();
}

// The rig and run figures travel in the checkpoint's loading arrays, in this fixed order.
void pack_run_state(const RunState& r, const System& s, CheckpointData& d) {
  d.loading_state = {r.rig.velocity, r.rig.ramp_time, r.rig.area, r.rig.grip_gap0, r.rig.gauge0,
                     static_cast<double>(r.max_steps), static_cast<double>(r.floaters_removed), r.critical_dt};
  for (const Mat3& g : s.model.grain_g)
    for (int k = 0; k < 9; ++k) d.loading_state.push_back(g(k / 3, k % 3));
  d.loading_ids.clear();
  for (const auto* list : {&r.rig.grip_bottom, &r.rig.grip_top, &r.rig.marker_low, &r.rig.marker_high}) {
    d.loading_ids.push_back(static_cast<std::uint32_t>(list->size()));
    d.loading_ids.insert(d.loading_ids.end(), list->begin(), list->end());
  }
}

void unpack_run_state(const CheckpointData& d, const std::string& path, RunState& r, System& s) {
  const auto& v = d.loading_state;
  if (v.size() < 8 || (v.size() - 8) % 9 != 0) throw InputError("checkpoint '" + path + "': loading state is malformed");
  r.rig.velocity = v[0];
  r.rig.ramp_time = v[1];
  r.rig.area = v[2];
  r.rig.grip_gap0 = v[3];
  r.rig.gauge0 = v[4];
  r.max_steps = static_cast<std::int64_t>(v[5]);
  r.floaters_removed = static_cast<int>(v[6]);
  r.critical_dt = v[7];
  s.model.grain_g.clear();
  for (std::size_t g = 8; g < v.size(); g += 9) {
    Mat3 m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = v[g + static_cast<std::size_t>(k)];
    s.model.grain_g.push_back(m);
  }
  std::size_t at = 0;
  for (auto* list : {&r.rig.grip_bottom, &r.rig.grip_top, &r.rig.marker_low, &r.rig.marker_high}) {
    if (at >= d.loading_ids.size()) throw InputError("checkpoint '" + path + "': loading ids are malformed");
    const std::size_t n = d.loading_ids[at++];
    if (at + n > d.loading_ids.size()) throw InputError("checkpoint '" + path + "': loading ids are malformed");
    list->assign(d.loading_ids.begin() + static_cast<std::ptrdiff_t>(at),
                 d.loading_ids.begin() + static_cast<std::ptrdiff_t>(at + n));
    for (std::uint32_t e : *list)
      if (e >= s.elements.size()) throw InputError("checkpoint '" + path + "': loading ids are out of range");
    at += n;
  }
}

}  // namespace

CheckpointData capture(const System& s, const RunState& r, const RunChecks& checks, std::uint64_t config_hash) {
  CheckpointData d = checkpoint_of(s);
  d.config_hash = config_hash;
  pack_run_state(r, s, d);
  d.run_state_json = run_state_json(checks, r);
  return d;
}

ResumeMarks resume_marks(const std::string& run_state, const std::string& source) {
  try {
    const nlohmann::json j = nlohmann::json::parse(run_state);
    if (!j.contains("csv_digest") || !j.contains("finished"))
      throw InputError(source + ": written by an earlier demcp, without the CSV digest that ties the folder's files "
                                "together; finish that run with the version that started it");
    return {j.at("csv_digest").get<std::uint64_t>(),
            j.at("finished").is_null() ? std::string() : j.at("finished").get<std::string>()};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": the run state is malformed (" + e.what() + ")");
  }
}

void restore_run_state(const CheckpointData& d, const std::string& path, RunState& r, System& s) {
  unpack_run_state(d, path, r, s);
  const std::string source = "checkpoint '" + path + "'";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(d.run_state_json);
    // Without them the grips have not turned yet.
    if (j.contains("grip_turn")) {
      const nlohmann::json& t = j.at("grip_turn");
      r.rig.turn = {.since = t.at(0).get<double>(), .from = t.at(1).get<double>(), .to = t.at(2).get<double>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": the run state is malformed (" + e.what() + ")");
  }
  if (j.contains("unloading")) r.unloading.restore(j.at("unloading"), source);
}

}  // namespace demcp
