// SPDX-License-Identifier: MIT
#include "demcp/config/generate_docs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "demcp/config/schema.hpp"

namespace demcp {

namespace {

// A table cell: Markdown reads '|' as a column break and <name> as an HTML tag.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string code(const std::string& text) {
  if (text.empty()) return "\"\"";
  std::string out = "`";
  out += cell(text);
  out += '`';
  return out;
}

std::string section_of(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

}  // namespace

std::string config_reference_markdown() {
  std::string out =
      "<!-- Generated from src/demcp/config/parameters.cpp by demcp_config_docs; do not edit. -->\n"
      "# Configuration reference\n\n"
      "A run is configured by a YAML file whose sections nest the dotted keys below "
      "(`bonds:` then `  modulus: 200e9` sets `bonds.modulus`; a dotted key such as "
      "`bonds.modulus: 200e9` works too). Every key is optional: the default is used when it "
      "is not set, and the run writes the fully resolved configuration to `config.yaml`.\n\n"
      "- `--set KEY=VALUE` on the command line overrides any key after the file is read, e.g. "
      "`--set loading.velocity=0.05` or `--set packing.lattice_cells=[8,8,8]`.\n"
      "- `base: other.yaml` at the top of a file first reads `other.yaml` (relative to the "
      "file); the file's own keys then override it.\n"
      "- Values are in SI units. A number may carry its unit (`gauge_diameter: 5e-3 m`); the "
      "unit is checked against the table, never converted.\n"
      "- Booleans are `true` or `false`; integers take no fraction; reals accept `1e9` and "
      "integers.\n"
      "- Ranges: `[a, b]` includes its ends, `(a, b)` excludes them; a list's range applies to "
      "each element.\n"
      "- A key that is unknown, of the wrong type or out of range stops the run with exit code 2 "
      "and a message naming the file, line, column and key. So does a second YAML document "
      "(`---`), a key or section written twice in one map, and a config or `base:` that is a "
      "folder, a device or larger than 1 MiB.\n"
      "- Sizes are checked before anything is allocated: the memory a run needs is estimated from "
      "the specimen, the radii, the porosity and the coordination (the bytes of each element and "
      "bond), and a run that needs more than the machine has available (MemAvailable, the cgroup "
      "limit, `ulimit -v`) stops with exit code 2 and both figures. A periodic cell must be three "
      "bonding cutoffs, 6 R_max (1 + g_b/2), wide along each edge.\n";

  std::vector<std::string> sections;
  for (const ParamSpec& spec : parameter_table()) {
    const std::string section = section_of(spec.key);
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      sections.push_back(section);
    }
  }
  for (const std::string& section : sections) {
    out += fmt::format("\n## {}\n\n", section.empty() ? "Top level" : "`" + section + "`");
    out += "| key | type | unit | default | allowed | description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const ParamSpec& spec : parameter_table()) {
      if (section_of(spec.key) != section) continue;
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", spec.key, type_name(spec),
                         cell(spec.unit), code(spec.default_value), cell(allowed_range(spec)),
                         cell(spec.doc));
    }
  }
  return out;
}

}  // namespace demcp
