// SPDX-License-Identifier: MIT
// File reading for the run-outcome and resume tests (scratch folders: support/cli.hpp).
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli.hpp"

namespace demcp::test {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline nlohmann::json json_file(const std::filesystem::path& p) { return nlohmann::json::parse(file_text(p)); }

// Every file under `dir`, by its path relative to it, with its bytes.
inline std::map<std::string, std::string> folder_bytes(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    if (f.is_regular_file()) files[std::filesystem::relative(f.path(), dir).string()] = file_text(f.path());
  return files;
}

// The CSV's data lines (without the header).
inline std::vector<std::string> csv_rows(const std::string& csv) {
  std::vector<std::string> rows;
  std::size_t begin = csv.find('\n');
  while (begin != std::string::npos && begin + 1 < csv.size()) {
    const std::size_t end = csv.find('\n', begin + 1);
    rows.push_back(csv.substr(begin + 1, end - begin - 1));
    begin = end;
  }
  return rows;
}

#ifndef DEMCP_TIME_LIMIT_SCALE
#define DEMCP_TIME_LIMIT_SCALE 1
#endif

// The demcp binary with `args`, killed after `seconds` (times DEMCP_TIME_LIMIT_SCALE in sanitizer
// builds; exit 124): a run that should stop at once must not hang the suite when it does not.
inline Result run_demcp_within(int seconds, const std::string& args) {
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  return run_shell("timeout " + std::to_string(seconds * DEMCP_TIME_LIMIT_SCALE) + " " + exe + " " + args);
}

// A cylinder of about 700 elements that fractures after about 1 200 steps at the default 5 m/s.
inline const std::string small_run =
    " --quiet --threads 1 --set specimen.shape=cylinder --set specimen.gauge_diameter=3e-3"
    " --set specimen.gauge_length=6e-3 --set output.record_every=20 --set output.vtk_every=100 --set output.plot=false";

}  // namespace demcp::test
