// SPDX-License-Identifier: MIT
#include "demcp/simulation/unloading.hpp"

#include <fmt/format.h>

#include "demcp/analysis/unloading_modulus.hpp"
#include "demcp/util/error.hpp"

namespace demcp {

void UnloadSchedule::at_record(const TensileReading& r, std::size_t index, double t, TensileRig& rig) {
  if (!branches_.empty()) {
    UnloadBranch& b = branches_.back();
    if (!b.end) {
      if (r.stress <= to_ * b.stress) {
        b.end = index;
        turn_grips(rig, t, 1.0);
      }
      return;
    }
    if (!b.rejoin) {
      if (r.strain < b.strain) return;
      b.rejoin = index;
    }
  }
  if (branches_.size() < at_.size() && r.strain >= at_[branches_.size()]) {
    branches_.push_back({.start = index, .end = std::nullopt, .rejoin = std::nullopt, .strain = r.strain, .stress = r.stress});
    turn_grips(rig, t, -1.0);
  }
}

bool UnloadSchedule::on_envelope(std::size_t index) const {
  for (const UnloadBranch& b : branches_)
    if (index > b.start && (!b.rejoin || index < *b.rejoin)) return false;
  return true;
}

std::vector<double> UnloadSchedule::moduli(std::span<const double> strain, std::span<const double> stress) const {
  std::vector<double> m;
  for (const UnloadBranch& b : branches_)
    if (b.end && *b.end < strain.size())
      m.push_back(unloading_modulus(strain.subspan(b.start, *b.end + 1 - b.start),
                                    stress.subspan(b.start, *b.end + 1 - b.start)));
  return m;
}

nlohmann::json UnloadSchedule::save() const {
  nlohmann::json j = nlohmann::json::array();
  auto index = [](const std::optional<std::size_t>& i) { return i ? nlohmann::json(*i) : nlohmann::json(nullptr); };
  for (const UnloadBranch& b : branches_) j.push_back({b.start, index(b.end), index(b.rejoin), b.strain, b.stress});
  return j;
}

void UnloadSchedule::restore(const nlohmann::json& j, const std::string& source) {
  try {
    branches_.clear();
    auto index = [](const nlohmann::json& v) {
      return v.is_null() ? std::optional<std::size_t>() : std::optional<std::size_t>(v.get<std::size_t>());
    };
    if (!j.is_array()) throw InputError(source + ": the unload-reload state is not a list");
    for (const nlohmann::json& b : j)
      branches_.push_back({.start = b.at(0).get<std::size_t>(),
                           .end = index(b.at(1)),
                           .rejoin = index(b.at(2)),
                           .strain = b.at(3).get<double>(),
                           .stress = b.at(4).get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": the unload-reload state is malformed (" + e.what() + ")");
  }
  if (branches_.size() > at_.size()) throw InputError(source + ": more unload-reload branches than loading.unload_at lists");
}

UnloadSchedule unload_schedule(const Config& config) {
  const std::vector<double>& at = config.get_real_list("loading.unload_at");
  const double max_strain = config.get_real("loading.max_strain");
  for (std::size_t k = 0; k < at.size(); ++k) {
    config.require(k == 0 || at[k] > at[k - 1], "loading.unload_at",
                   fmt::format("element {} ({:g}) is not above element {} ({:g}); allowed: increasing strains", k + 1,
                               at[k], k, k == 0 ? 0.0 : at[k - 1]));
    config.require(at[k] < max_strain, "loading.unload_at",
                   fmt::format("element {} ({:g}) is not below loading.max_strain ({:g}), where the test stops", k + 1,
                               at[k], max_strain));
  }
  return {at, config.get_real("loading.unload_to")};
}

}  // namespace demcp
