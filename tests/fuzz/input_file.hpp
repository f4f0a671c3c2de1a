// SPDX-License-Identifier: MIT
// The file a fuzz target hands its input to the reader through: one per fuzzing process, in the
// system's temporary folder, removed when libFuzzer exits.
#pragma once
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace demcp::fuzz {

// demcp_fuzz_<name>_<pid><extension>. Call it from one place per target: the removal is registered
// after the path is built, so it runs before the path is destroyed.
inline const std::filesystem::path& input_path(const std::string& name, const std::string& extension) {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("demcp_fuzz_" + name + "_" + std::to_string(::getpid()) + extension);
  static const bool cleanup = std::atexit([] { std::remove(path.c_str()); }) == 0;
  (void)cleanup;
  return path;
}

// Writes the input's bytes to `path`; a failed write is a fault of the harness (abort).
inline void write_input(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  if (std::fclose(file) != 0) std::abort();
}

}  // namespace demcp::fuzz
