// SPDX-License-Identifier: MIT
// run_program passes its arguments verbatim, with no shell in between, and reports the exit status.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "demcp/util/process.hpp"

namespace fs = std::filesystem;
using demcp::run_program;

TEST(Process, ArgumentsReachTheProgramVerbatim) {
  // test(1) compares its two operands: status 0 only if each arrived exactly as written.
  const fs::path marker = fs::temp_directory_path() / ("demcp_process_" + std::to_string(getpid()));
  fs::remove(marker);
  const std::string odd = "a 'b' \"c\"; touch " + marker.string() + " $(touch " + marker.string() + ") `touch " +
                          marker.string() + "`\nd";
  EXPECT_EQ(run_program({"/usr/bin/test", odd, "=", odd}, true), 0);
  EXPECT_EQ(run_program({"/usr/bin/test", odd, "=", odd + " "}, true), 1);
  EXPECT_FALSE(fs::exists(marker));
}

TEST(Process, ExitStatusAndFailureToStart) {
  EXPECT_EQ(run_program({"/bin/sh", "-c", "exit 3"}, true), 3);
  EXPECT_EQ(run_program({"/nonexistent/program"}, true), -1);
  // Never looked up in PATH: a bare name is refused.
  EXPECT_EQ(run_program({"true"}, true), -1);
  EXPECT_EQ(run_program({}, true), -1);
}
