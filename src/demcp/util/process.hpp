// SPDX-License-Identifier: MIT
// Running a helper program (the plotting scripts) without a shell: the arguments go to the program
// as they are, so no quote, `;`, `$( )` or newline in a user's path or name is ever interpreted.
#pragma once
#include <string>
#include <vector>

namespace demcp {

// Runs the program at argv[0], an absolute path (never looked up in PATH), with the arguments
// argv[1..] verbatim, and waits for it. `quiet` sends its stdout and stderr to /dev/null.
// Returns its exit status; -1 when it could not be started or did not exit normally (a signal).
int run_program(const std::vector<std::string>& argv, bool quiet);

}  // namespace demcp
