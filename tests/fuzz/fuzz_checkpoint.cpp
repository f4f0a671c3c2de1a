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
#include "input_file.hpp"

namespace {

const std::filesystem::path& input_path() { return demcp::fuzz::input_path("checkpoint", ".bin"); }

void read_input(const std::uint8_t* data, std::size_t size) {
  demcp::fuzz::write_input(input_path(), data, size);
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
