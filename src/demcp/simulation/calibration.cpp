// SPDX-License-Identifier: MIT
// The reference materials of the calibration: where the data folder is, the table of cubic elastic
// constants it holds, and what a fit target must satisfy. The probe, the fit and the domain map are in
// elastic_report.cpp, pair_family.cpp, pair_fit.cpp and domain_map.cpp.
#include "demcp/simulation/calibration.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "demcp/util/error.hpp"
#include "demcp/util/locations.hpp"

namespace demcp {

namespace {
constexpr const char* kMaterialFile = "cubic_elastic_constants.csv";

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

std::vector<MaterialEntry> material_table() {
  const std::filesystem::path path = resource_dir(Resource::data) / kMaterialFile;
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path.string()));
  std::vector<MaterialEntry> table;
  std::vector<std::string> header;
  std::string line;
  int line_no = 0;
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(fmt::format("{}: header has no column '{}'", path.string(), name));
    return static_cast<std::size_t>(it - header.begin());
  };
  std::size_t id = 0, name = 0, structure = 0, c11 = 0, c12 = 0, c44 = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string> fields = split_csv_line(line);
    if (header.empty()) {
      header = fields;
      id = column("id"), name = column("name"), structure = column("structure"), c11 = column("C11_GPa"), c12 = column("C12_GPa"),
      c44 = column("C44_GPa");
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", path.string(), line_no, fields.size(),
                                   header.size()));
    auto gpa = [&](std::size_t k) {
      char* end = nullptr;
      const double v = std::strtod(fields[k].c_str(), &end);
      if (end == fields[k].c_str() || *end != '\0')
        throw InputError(fmt::format("{}:{}: column '{}' is not a number: '{}'", path.string(), line_no, header[k],
                                     fields[k]));
      return v * 1e9;
    };
    table.push_back({fields[id], fields[name], fields[structure], {gpa(c11), gpa(c12), gpa(c44)}});
  }
  return table;
}

bool is_metal(const MaterialEntry& m) {
  return m.structure == "fcc" || m.structure == "bcc" || m.structure == "B2" || m.structure == "γ/γ′";
}

CubicTarget material_constants(const std::string& id) {
  const std::vector<MaterialEntry> table = material_table();
  std::string ids;
  for (const MaterialEntry& m : table) {
    if (m.id == id) return m.constants;
    ids += (ids.empty() ? "" : ", ") + m.id;
  }
  throw InputError(fmt::format("--material '{}': unknown material; allowed: {}", id, ids));
}

void require_valid_target(const CubicTarget& t) {
  const std::string target =
      fmt::format("fit target C11 = {:g} GPa, C12 = {:g} GPa, C44 = {:g} GPa", t.C11 * 1e-9, t.C12 * 1e-9, t.C44 * 1e-9);
  if (!std::isfinite(t.C11) || !std::isfinite(t.C12) || !std::isfinite(t.C44))
    throw InputError(target + ": a constant is not a finite number");
  // Diamond, the stiffest crystal, has C11 = 1 080 GPa; a metal's constants are tens to hundreds of GPa.
  constexpr double lowest = 1e6, highest = 1e13;  // Pa
  const bool in_range = std::abs(t.C11) <= highest && std::abs(t.C12) <= highest && std::abs(t.C44) <= highest &&
                        std::abs(t.C11) >= lowest && std::abs(t.C44) >= lowest;
  // Born stability of a cubic crystal: its three eigen-moduli C11 - C12, C11 + 2 C12 and C44 positive.
  if (!(t.C11 - t.C12 > 0 && t.C11 + 2 * t.C12 > 0 && t.C44 > 0))
    throw InputError(fmt::format("{}: not a stable cubic crystal (Born: C11 - C12 > 0, C11 + 2 C12 > 0, C44 > 0; here "
                                 "C11 - C12 = {:g}, C11 + 2 C12 = {:g}, C44 = {:g} GPa)",
                                 target, (t.C11 - t.C12) * 1e-9, (t.C11 + 2 * t.C12) * 1e-9, t.C44 * 1e-9));
  if (!in_range)
    throw InputError(target + ": outside the constants of any crystal; allowed: |C11|, |C44| in [0.001, 10000] GPa "
                              "and |C12| <= 10000 GPa");
}

}  // namespace demcp
