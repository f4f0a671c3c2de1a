// SPDX-License-Identifier: MIT
// Runs a program from an argument vector, without a shell, in a chosen working folder, with its
// stdout and stderr together: for the tests whose arguments hold quotes, `;`, `$( )` and newlines.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.hpp"

namespace demcp::test {

// Starts argv (argv[0] an absolute path) in `cwd`; its output goes to the pipe whose read end is
// returned in `out_fd`. Returns the child's pid.
inline pid_t start_argv(const std::vector<std::string>& argv, const std::filesystem::path& cwd, int& out_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  out_fd = fds[0];
  return pid;
}

// Reads the child's output to its end and waits for it.
inline Result finish_argv(pid_t pid, int out_fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(out_fd, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  close(out_fd);
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result run_argv(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {}) {
  int fd = -1;
  const pid_t pid = start_argv(argv, cwd, fd);
  return finish_argv(pid, fd);
}

// The demcp under test (DEMCP_BINARY or the one built with the tests), as an absolute path.
inline std::string demcp_binary() {
  const char* exe = std::getenv("DEMCP_BINARY") ? std::getenv("DEMCP_BINARY") : DEMCP_TEST_BINARY;
  return std::filesystem::absolute(exe).string();
}

}  // namespace demcp::test
