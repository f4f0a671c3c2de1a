// SPDX-License-Identifier: MIT
// libFuzzer: load_config on arbitrary bytes as a YAML file must return or throw InputError; anything
// else (a crash, a sanitizer report, another exception, a hang) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "demcp/config/config.hpp"
#include "demcp/util/error.hpp"
#include "input_file.hpp"

namespace {

// A folder of its own, so that a relative `base:` key in the input finds only the input itself;
// removed when libFuzzer exits.
const std::filesystem::path& input_dir() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demcp_fuzz_config_" + std::to_string(::getpid()));
  return dir;
}

const std::string& input_path() {
  static const std::string path = [] {
    std::filesystem::create_directories(input_dir());
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(input_dir(), ignored);
    });
    return (input_dir() / "input.yaml").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  demcp::fuzz::write_input(input_path(), data, size);
  try {
    demcp::load_config(input_path(), {});
  } catch (const demcp::InputError&) {
  }
  return 0;
}
