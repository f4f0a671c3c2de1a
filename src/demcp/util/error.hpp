// SPDX-License-Identifier: MIT
// Error types and the exit codes of the command line (README): 1 internal, 2 bad input, 3 numerical failure.
#pragma once
#include <stdexcept>
#include <string>

namespace demcp {

enum class ExitCode : int { ok = 0, internal = 1, bad_input = 2, numerical = 3 };

// Bad input: the message names file, line, column and key where they are known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Instability or NaN: the message names the step and element.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demcp
