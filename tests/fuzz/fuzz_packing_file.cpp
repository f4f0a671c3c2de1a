// SPDX-License-Identifier: MIT
// libFuzzer: read_packing_file on arbitrary bytes must throw InputError or return a packing that the
// bonding can use: finite positions in its box [0, H], finite positive radii. Anything else (a crash,
// a sanitizer report, another exception, a hang, a packing that breaks those facts) is a bug.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "demcp/packing/packing.hpp"
#include "demcp/util/error.hpp"
#include "input_file.hpp"

namespace {

const std::filesystem::path& input_path() { return demcp::fuzz::input_path("packing", ".txt"); }

void check(const demcp::Packing& p) {
  if (p.x.empty() || p.x.size() != p.radius.size()) std::abort();
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(p.cell.H(a, a)) || !(p.cell.H(a, a) >= 0)) std::abort();
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (!std::isfinite(p.radius[i]) || !(p.radius[i] > 0)) std::abort();
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(p.x[i][a]) || p.x[i][a] < 0 || p.x[i][a] > p.cell.H(a, a)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  demcp::fuzz::write_input(input_path(), data, size);
  try {
    check(demcp::read_packing_file(input_path().string()));
  } catch (const demcp::InputError&) {
  }
  return 0;
}
