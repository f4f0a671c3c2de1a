// SPDX-License-Identifier: MIT
// Shared by the command-line tests: run the demcp binary (DEMCP_BINARY or the one built with the
// tests) or a shell command, with its exit code and its stdout and stderr together.
#pragma once
#include <sys/wait.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace demcp::test {

struct Result {
  int code;
  std::string output;
};

inline Result run_shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result run_demcp(const std::string& args) {
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  return run_shell(std::string(exe) + " " + args);
}

// The source tree (its examples, scripts and data): CTest passes it as DEMCP_SOURCE_DIR.
inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("DEMCP_SOURCE_DIR");
  if (dir == nullptr) {
    std::fputs("DEMCP_SOURCE_DIR is not set: run the tests with ctest, or set it to the source tree\n", stderr);
    std::exit(2);
  }
  return dir;
}

// A new, empty folder demcp_<tag>_<pid> under the system's temporary folder (one per test process).
inline std::filesystem::path scratch_dir(const std::string& tag) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demcp_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path write_text(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace demcp::test
