// SPDX-License-Identifier: MIT
// What the commands of the demcp command line share: the common flags (CONFIG, --out, --set,
// --threads, --quiet) with one meaning and help text, loading the configuration, output folders and
// files, and the progress line of the long commands.
#pragma once
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "demcp/config/config.hpp"

namespace demcp::cli {

struct CommonArgs {
  std::string config;
  std::string out;
  std::vector<std::string> sets;
  int threads = 0;  // 0: by the problem size (backend/threads.hpp)
  bool quiet = false;
};

// Which of the common flags a command takes besides --threads and --quiet (which all take).
enum Takes : unsigned { kConfig = 1, kOutFolder = 2, kSet = 4, kAll = kConfig | kOutFolder | kSet };

// Adds the common flags to `cmd`: CONFIG (positional), --out FOLDER (default `default_out`), --set,
// --threads, --quiet, as `takes` says.
void add_common_options(CLI::App* cmd, CommonArgs& a, unsigned takes, const std::string& default_out);

// The configuration: CONFIG (or the built-in default) with the --set overrides, then `extra_sets`.
Config load(const CommonArgs& a, const std::vector<std::string>& extra_sets = {});

// --out, else results/<fallback>, created.
std::filesystem::path command_output_dir(const CommonArgs& a, const std::string& fallback);

// An earlier result is replaced only with --force; the check before the work fails fast, the
// exclusive write at the end holds against a command started at the same time. Temporary files a
// killed command left for `path` go first.
void check_result_file(const std::filesystem::path& path, const std::vector<std::filesystem::path>& inputs,
                       bool force, const std::string& what);
void write_result(const std::filesystem::path& path, const std::string& content, bool force);
// The result file `name` of a command that reads the config: in command_output_dir(a, command),
// checked by check_result_file with the config file (if any) as its input.
std::filesystem::path config_result_file(const CommonArgs& a, const std::string& command, const std::string& name,
                                         bool force);

// Sets the thread count of the parallel loops of a command that is not a run (--threads; 0: the
// machine's free cores).
void use_threads(const CommonArgs& a);

// The progress line of a long command on stderr, e.g. "fit: probe 2 of at most 4  0:12", so that
// stdout holds the results only. On a terminal it is redrawn in place, otherwise one line per update;
// nothing with --quiet.
class Progress {
 public:
  Progress(std::string command, bool quiet);
  ~Progress();
  void update(const std::string& what);

 private:
  std::string command_;
  bool quiet_, terminal_, drawn_ = false;
  double t0_;
};

// A command: its subcommand and what runs it once the arguments are parsed.
struct Command {
  CLI::App* app;
  std::function<int()> execute;
};

}  // namespace demcp::cli
