// SPDX-License-Identifier: MIT
// libFuzzer: read_checkpoint on arbitrary bytes must return or throw InputError; anything else (a crash,
// a sanitizer report, another exception, a huge allocation) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "demcp/io/checkpoint.hpp"
#include "demcp/util/error.hpp"

namespace {

// One file per fuzzing process, removed when libFuzzer exits (the handler is registered after the
// path is built, so it runs before the path is destroyed).
const std::filesystem::path& input_path() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("demcp_fuzz_checkpoint_" + std::to_string(::getpid()) + ".bin");
  static const bool cleanup = std::atexit([] { std::remove(path.c_str()); }) == 0;
  (void)cleanup;
  return path;
}

void read_input(const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(input_path().c_str(), "wb");
  if (file == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  if (std::fclose(file) != 0) std::abort();
  try {
    demcp::read_checkpoint(input_path());
  } catch (const demcp::InputError&) {
  }
}

}  // namespace

// Each input is read twice: as it is, and with its last 4 bytes replaced by the CRC-32 of the rest, so
// that mutations also reach the content checks behind the checksum.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_input(data, size);
  if (size < 4) return 0;
  std::vector<std::uint8_t> sealed(data, data + size);
  const std::uint32_t crc = demcp::crc32(std::as_bytes(std::span(sealed.data(), size - 4)));
  std::memcpy(sealed.data() + size - 4, &crc, 4);
  read_input(sealed.data(), size);
  return 0;
}
