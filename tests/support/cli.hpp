// SPDX-License-Identifier: MIT
// Shared by the command-line tests: run the demcp binary (DEMCP_BINARY or the one built with the
// tests) or a shell command, with its exit code and its stdout and stderr together.
#pragma once
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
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

}  // namespace demcp::test
