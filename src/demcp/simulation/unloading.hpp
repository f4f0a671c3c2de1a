// SPDX-License-Identifier: MIT
// Unload-reload in a tensile test (loading.unload_at, loading.unload_to): at each listed extensometer
// strain the grips turn back until the stress has fallen to unload_to of its value there, then turn
// forward and pull on at the original speed. Each turn is the rig's half-cosine blend (GripTurn), so
// the stress goes on rising for half a turn after the listed strain and falls a little below unload_to
// before the grips pull again. The schedule acts on the run's scheduled records only, and its state
// travels in the checkpoint, so a resumed run turns at the same steps.
#pragma once
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "demcp/config/config.hpp"
#include "demcp/loading/tensile.hpp"

namespace demcp {

// One unload-reload excursion, by the indices of its records in the run's curve.
struct UnloadBranch {
  std::size_t start = 0;              // the record at which the grips turned back
  std::optional<std::size_t> end;     // the record at which the stress had fallen far enough: they turned forward
  std::optional<std::size_t> rejoin;  // the first record past the start's strain again: the excursion is over
  double strain = 0, stress = 0;      // at the start
};

class UnloadSchedule {
 public:
  // `at`: increasing extensometer strains (validated by the caller); `to` in (0, 1).
  UnloadSchedule(std::vector<double> at, double to) : at_(std::move(at)), to_(to) {}

  // After record `index` of the curve, at time t: turns the grips back when the strain has reached the
  // next listed one, forward when the stress has fallen to `to` of its value there.
  void at_record(const TensileReading& r, std::size_t index, double t, TensileRig& rig);

  // Between a turn back and the record that regains its strain: the stress is low by design there,
  // so no fracture is looked for, and the curve's metrics (Young's modulus, yield, ultimate) leave
  // these records out.
  bool in_excursion() const { return !branches_.empty() && !branches_.back().rejoin; }
  bool on_envelope(std::size_t index) const;

  // unloading_modulus of each finished unloading branch (records start..end), in order.
  std::vector<double> moduli(std::span<const double> strain, std::span<const double> stress) const;
  const std::vector<UnloadBranch>& branches() const { return branches_; }

  // The branches as a JSON list for the checkpoint, and back; restore throws InputError naming
  // `source` when the JSON is not what save wrote.
  nlohmann::json save() const;
  void restore(const nlohmann::json& j, const std::string& source);

 private:
  std::vector<double> at_;
  double to_;
  std::vector<UnloadBranch> branches_;
};

// The schedule of the config's loading.unload_at and loading.unload_to. Throws InputError naming
// where unload_at was set unless its strains increase and lie below loading.max_strain (the table
// has checked that each is positive and that unload_to is in (0, 1)).
UnloadSchedule unload_schedule(const Config& config);

}  // namespace demcp
