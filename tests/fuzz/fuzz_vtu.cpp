// SPDX-License-Identifier: MIT
// libFuzzer: read_vtu on arbitrary bytes must throw InputError or return arrays of the sizes it
// announces, with every line joining two of the points. Anything else (a crash, a sanitizer report,
// another exception, a huge allocation, a hang) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "demcp/io/vtu_reader.hpp"
#include "demcp/util/error.hpp"
#include "input_file.hpp"

namespace {

const std::filesystem::path& input_path() { return demcp::fuzz::input_path("vtu", ".vtu"); }

void check(const demcp::VtuData& d) {
  if (d.xyz.size() != 3 * d.n_points || d.lines.size() != 2 * d.n_lines) std::abort();
  for (const std::int64_t p : d.lines)
    if (p < 0 || static_cast<std::uint64_t>(p) >= d.n_points) std::abort();
  for (const auto& [name, a] : d.point_fields)
    if (a.values.size() != d.n_points * static_cast<std::size_t>(a.components)) std::abort();
  for (const auto& [name, a] : d.cell_fields)
    if (a.values.size() != d.n_lines * static_cast<std::size_t>(a.components)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  demcp::fuzz::write_input(input_path(), data, size);
  try {
    check(demcp::read_vtu(input_path()));
  } catch (const demcp::InputError&) {
  }
  return 0;
}
