// SPDX-License-Identifier: MIT
// A tensile run that owns everything it needs (config, System, run state, checks, the driver of its
// loop): the object a caller steps, records, summarises and checkpoints at will. `demcp run` is
// start (or resume) followed by driver().step to the end and driver().finish (tensile_run.cpp, where
// the set-up lives).
#pragma once
#include <filesystem>
#include <memory>
#include <optional>

#include "demcp/simulation/tensile_driver.hpp"

namespace demcp {

class TensileSimulation {
 public:
  // A new run: builds the specimen, claims opt.out_dir (run_tensile_test's checks and refusals),
  // writes config.yaml and the first record and frame.
  static std::unique_ptr<TensileSimulation> start(const Config& config, const RunOptions& opt);
  // The run in `dir` from its latest checkpoint, with resume_tensile_test's checks and refusals.
  // When it is already at its step limit it says so on standard output, touches nothing and has no
  // driver (at_step_limit).
  static std::unique_ptr<TensileSimulation> resume(const std::filesystem::path& dir, const RunOptions& opt);

  bool at_step_limit() const { return !driver_.has_value(); }
  TensileDriver& driver() { return *driver_; }
  const System& system() const { return s_; }
  const Config& config() const { return config_; }

  TensileSimulation(const TensileSimulation&) = delete;
  TensileSimulation& operator=(const TensileSimulation&) = delete;

 private:
  explicit TensileSimulation(Config config) : config_(std::move(config)) {}

  // The driver holds references to these: the object never moves (it lives behind a unique_ptr).
  Config config_;
  System s_;
  RunState st_;
  std::optional<RunChecks> checks_;
  std::optional<TensileDriver> driver_;
};

}  // namespace demcp
