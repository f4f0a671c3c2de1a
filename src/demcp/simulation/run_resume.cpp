// SPDX-License-Identifier: MIT
#include "demcp/simulation/run_resume.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "demcp/util/error.hpp"

namespace demcp {

std::uint64_t kept_output_step(std::uint64_t step, std::int64_t every) {
  if (step == 0) return 0;
  const bool on_schedule = every > 0 && step % static_cast<std::uint64_t>(every) == 0;
  return on_schedule ? step : step - 1;
}

void RowDigest::add(std::span<const double> row) {
  for (double v : row) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(std::isnan(v) ? NAN : v);
    for (int k = 0; k < 8; ++k, bits >>= 8) {
      hash_ ^= bits & 0xffu;
      hash_ *= 1099511628211ull;
    }
  }
}

void remove_frames_after(const std::filesystem::path& frames_dir, std::uint64_t step) {
  std::error_code ec;
  if (!std::filesystem::is_directory(frames_dir, ec)) return;
  std::vector<std::filesystem::path> doomed;
  for (const auto& f : std::filesystem::directory_iterator(frames_dir)) {
    const std::string name = f.path().filename().string();
    if (!name.starts_with("frame_") || !name.ends_with(".vtu")) continue;
    const std::string digits = name.substr(6, name.size() - 10);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 19) continue;
    if (std::stoull(digits) > step) doomed.push_back(f.path());
  }
  for (const auto& p : doomed) std::filesystem::remove(p);
}

CurveSoFar read_curve_so_far(const std::filesystem::path& csv, std::uint64_t keep_up_to_step) {
  const std::size_t columns = stress_strain_columns.size();
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw InputError("'" + csv.string() + "': cannot be read; the run folder has no stress_strain.csv");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CurveSoFar c;
  std::size_t begin = text.find('\n');
  if (begin == std::string::npos) throw InputError("'" + csv.string() + "': no complete header line");
  std::vector<double> row;
  std::size_t line_no = 1;
  for (std::size_t end = text.find('\n', ++begin); end != std::string::npos; begin = end + 1, end = text.find('\n', begin)) {
    ++line_no;
    row.clear();
    const char* p = text.data() + begin;
    const char* stop = text.data() + end;
    while (p < stop) {
      char* next = nullptr;
      row.push_back(std::strtod(p, &next));
      if (next == p || (next < stop && *next != ',') || next > stop) {
        const char* field_end = std::find(p, stop, ',');
        throw InputError("'" + csv.string() + "', line " + std::to_string(line_no) + ": '" +
                         std::string(p, field_end) + "' is not a number (not a row of numbers)");
      }
      p = next + 1;
    }
    if (row.size() != columns)
      throw InputError("'" + csv.string() + "', line " + std::to_string(line_no) + ": " + std::to_string(row.size()) +
                       " values, not " + std::to_string(columns));
    const StressStrainRow r = row_of(row);
    if (!(r.step <= static_cast<double>(keep_up_to_step))) continue;
    c.digest.add(row);
    c.rows.push_back(r);
  }
  return c;
}

}  // namespace demcp
