// SPDX-License-Identifier: MIT
#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <fmt/format.h>

#include "demcp/backend/threads.hpp"
#include "demcp/io/atomic_file.hpp"
#include "demcp/io/progress.hpp"
#include "demcp/util/output_files.hpp"

namespace demcp::cli {

namespace fs = std::filesystem;

void add_common_options(CLI::App* cmd, CommonArgs& a, unsigned takes, const std::string& default_out) {
  if (takes & kConfig)
    cmd->add_option("config", a.config, "YAML configuration file (default: the built-in examples/default.yaml)")
        ->check(CLI::ExistingFile);
  if (takes & kOutFolder) cmd->add_option("--out", a.out, "Output folder (default " + default_out + ")");
  if (takes & kSet) cmd->add_option("--set", a.sets, "Override a key: --set loading.velocity=2.5");
  cmd->add_option("--threads", a.threads,
                  fmt::format("Threads (default: one per {} elements, up to all free cores)", threads::elements_per_thread))
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", a.quiet, "No progress output");
}

Config load(const CommonArgs& a, const std::vector<std::string>& extra_sets) {
  std::vector<std::string> sets = a.sets;
  sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
  return a.config.empty() ? default_config(sets) : load_config(a.config, sets);
}

fs::path command_output_dir(const CommonArgs& a, const std::string& fallback) {
  const fs::path out = a.out.empty() ? fs::path("results") / fallback : fs::path(a.out);
  fs::create_directories(out);
  return out;
}

void check_result_file(const fs::path& path, const std::vector<fs::path>& inputs, bool force, const std::string& what) {
  remove_stale_temp_files_of(path);
  check_output_file(path, inputs, force, what);
}

fs::path config_result_file(const CommonArgs& a, const std::string& command, const std::string& name, bool force) {
  const fs::path file = command_output_dir(a, command) / name;
  std::vector<fs::path> inputs;
  if (!a.config.empty()) inputs.emplace_back(a.config);
  check_result_file(file, inputs, force, command + ": output");
  return file;
}

void write_result(const fs::path& path, const std::string& content, bool force) {
  if (force) write_file_atomically(path, content);
  else write_new_file_atomically(path, content);
}

void use_threads(const CommonArgs& a) { threads::configure_threads(a.threads); }

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Progress::Progress(std::string command, bool quiet)
    : command_(std::move(command)), quiet_(quiet), terminal_(::isatty(2) == 1), t0_(now_s()) {}

Progress::~Progress() {
  if (drawn_ && terminal_) std::cerr << "\n";
}

void Progress::update(const std::string& what) {
  if (quiet_) return;
  const std::string line = fmt::format("{}: {}  {}", command_, what, format_duration(now_s() - t0_));
  // \33[K clears what a longer earlier line left on the terminal.
  if (terminal_) std::cerr << "\r" << line << "\33[K" << std::flush;
  else std::cerr << line << "\n";
  drawn_ = true;
}

}  // namespace demcp::cli
