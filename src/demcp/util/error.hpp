// SPDX-License-Identifier: MIT
// Error types and the exit codes of the command line (README): 1 internal, 2 bad input, 3 numerical failure.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace demcp {

enum class ExitCode : int { ok = 0, internal = 1, bad_input = 2, numerical = 3 };

// Where bad input was written, as far as it is known: for callers that report it in their own terms
// (the Python module's ConfigError attributes). The message already names all of it.
struct InputLocation {
  std::string key{};     // the config key, or empty
  std::string source{};  // the file, "--set KEY=VALUE", or empty
  int line = 0;        // 1-based; 0 when the source has no position
  int column = 0;
};

// Bad input: the message names file, line, column and key where they are known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  InputError(const std::string& message, InputLocation location)
      : std::runtime_error(message), location_(std::move(location)) {}
  const InputLocation& location() const { return location_; }

 private:
  InputLocation location_;
};

// Instability or NaN: the message names the step and element.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demcp
