// SPDX-License-Identifier: MIT
#include "demcp/config/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "demcp/util/error.hpp"

namespace demcp {

namespace {

using detail::ConfigValue;

// What is wrong with one value, without where it was written (the caller adds that).
struct Problem {
  std::string what;
};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The "what is allowed" half of an error message.
std::string allowed(const ParamSpec& spec) {
  const std::string unit = spec.unit.empty() ? "" : " in " + spec.unit;
  const std::string range = allowed_range(spec);
  const std::string bounds = range == "any" ? "" : ", " + range;
  switch (spec.type) {
    case ParamType::boolean: return "true or false";
    case ParamType::integer: return "an integer" + bounds;
    case ParamType::real: return "a real number" + unit + bounds;
    case ParamType::string: return "a string";
    case ParamType::choice: return range;
    case ParamType::real_list: {
      const std::string list = spec.list_length > 0
                                   ? fmt::format("a list of {} real numbers", spec.list_length)
                                   : std::string("a list of real numbers");
      return list + unit + (range == "any" ? "" : ", each " + range);
    }
  }
  return "?";
}

[[noreturn]] void fail(const Origin& origin, const std::string& key, const std::string& what) {
  throw InputError(fmt::format("{}: key '{}': {}", origin.where(), key, what),
                   {key, origin.source, origin.line, origin.column});
}

[[noreturn]] void reject(const ParamSpec& spec, const Origin& origin, const std::string& what) {
  fail(origin, spec.key, what + "; allowed: " + allowed(spec));
}

[[noreturn]] void reject_unknown(const Origin& origin, const std::string& key) {
  fail(origin, key,
       fmt::format("unknown key; did you mean '{}'? (docs/config.md lists every key)",
                   closest_key(key)));
}

// A YAML node's kind in words, for "a map where a real number is expected".
std::string describe(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "no value";
  return fmt::format("the single value '{}'", node.Scalar());
}

double parse_real(const ParamSpec& spec, std::string_view text) {
  // A number may carry its unit ("5e-3 m"); it is checked against the table, never converted.
  std::string_view number = text;
  std::string_view unit;
  if (const auto space = text.find_first_of(" \t"); space != std::string_view::npos) {
    number = text.substr(0, space);
    unit = trim(text.substr(space));
  }
  if (number.size() > 1 && number[0] == '+' && number[1] != '-') number.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (number.empty() || ec != std::errc() || end != number.data() + number.size() ||
      !std::isfinite(value)) {
    throw Problem{fmt::format("'{}' is not a finite real number", text)};
  }
  if (!unit.empty() && unit != spec.unit) {
    throw Problem{spec.unit.empty()
                      ? fmt::format("'{}' carries the unit '{}' but the key is dimensionless",
                                    text, unit)
                      : fmt::format("'{}' is in '{}' but the key takes {} (units are checked, "
                                    "not converted)",
                                    text, unit, spec.unit)};
  }
  return value;
}

std::int64_t parse_integer(std::string_view text) {
  std::string_view digits = text;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    throw Problem{fmt::format("'{}' is not an integer", text)};
  }
  return value;
}

void check_range(const ParamSpec& spec, double value, std::string_view text) {
  if (!in_range(spec, value)) throw Problem{fmt::format("{} is out of range", text)};
}

ConfigValue parse_scalar(const ParamSpec& spec, std::string_view text) {
  switch (spec.type) {
    case ParamType::boolean:
      if (text == "true") return true;
      if (text == "false") return false;
      throw Problem{fmt::format("'{}' is not a boolean", text)};
    case ParamType::integer: {
      const std::int64_t value = parse_integer(text);
      check_range(spec, static_cast<double>(value), text);
      return value;
    }
    case ParamType::real: {
      const double value = parse_real(spec, text);
      check_range(spec, value, text);
      return value;
    }
    case ParamType::string: return std::string(text);
    case ParamType::choice:
      for (const std::string& choice : spec.choices) {
        if (text == choice) return choice;
      }
      throw Problem{fmt::format("'{}' is not one of the choices", text)};
    case ParamType::real_list: break;
  }
  throw Problem{fmt::format("the single value '{}' where a list is expected", text)};
}

ConfigValue parse_node(const ParamSpec& spec, const YAML::Node& node) {
  if (spec.type == ParamType::real_list) {
    if (!node.IsSequence()) throw Problem{describe(node) + " where a list is expected"};
    if (spec.list_length > 0 && node.size() != static_cast<std::size_t>(spec.list_length)) {
      throw Problem{fmt::format("a list of {} elements", node.size())};
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node element = node[i];
      try {
        if (!element.IsScalar()) throw Problem{describe(element) + " where a number is expected"};
        const double value = parse_real(spec, element.Scalar());
        check_range(spec, value, element.Scalar());
        values.push_back(value);
      } catch (const Problem& problem) {
        throw Problem{fmt::format("element {}: {}", i + 1, problem.what)};
      }
    }
    return values;
  }
  if (node.IsNull()) {
    if (spec.type == ParamType::string) return std::string();
    throw Problem{"no value given"};
  }
  if (!node.IsScalar()) throw Problem{describe(node) + " where a single value is expected"};
  return parse_scalar(spec, node.Scalar());
}

ConfigValue parse_text(const ParamSpec& spec, const std::string& text) {
  if (spec.type == ParamType::string) return text;
  if (spec.type != ParamType::real_list) return parse_scalar(spec, trim(text));
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Problem{fmt::format("'{}' is not a YAML list ({})", text, e.msg)};
  }
  return parse_node(spec, node);
}

bool is_group(const std::string& name) {
  const std::string prefix = name + ".";
  for (const ParamSpec& spec : parameter_table()) {
    if (spec.key.starts_with(prefix)) return true;
  }
  return false;
}

Origin origin_of(const std::string& path, const YAML::Mark& mark) {
  // yaml-cpp counts lines and columns from 0.
  return Origin{path, mark.line + 1, mark.column + 1};
}

// Larger than any config needs (the fully resolved one with its comments is about 12 kB).
constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;

// "file:line:1" of the document marker that starts the second document of `text`.
// The first line that is not blank, a comment, a document marker or a directive; 0 when none is.
int first_content_line(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string_view t = trim(line);
    if (!t.empty() && t.front() != '#' && t.front() != '%' && t != "---" && t != "..." && t != "~" && t != "null")
      return number;
  }
  return 0;
}

// The line where a second YAML document starts: a `---` marker after content, or content after a
// `...` end marker; 0 when the text holds one document. yaml-cpp's LoadAll would tell, but it never
// returns on some inputs (0.7 loops on ",t"), so the markers are found here and Load reads the first.
int second_document_line(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  bool content = false;  // a marker before any content opens the first document
  bool ended = false;    // after `...`, any content is a second document
  while (std::getline(lines, line)) {
    ++number;
    const std::string_view t = trim(line);
    if (t.starts_with("---") && (t.size() == 3 || t[3] == ' ' || t[3] == '\t')) {
      if (content) return number;
      content = true;
    } else if (t == "...") {
      ended = content;
    } else if (!t.empty() && t.front() != '#' && !t.starts_with("%")) {
      if (ended) return number;
      content = true;
    }
  }
  return 0;
}

}  // namespace

std::string Origin::where() const {
  if (source.empty()) return "default";
  if (line > 0) return fmt::format("{}:{}:{}", source, line, column);
  return source;
}

Config::Config() {
  const auto& table = parameter_table();
  entries_.reserve(table.size());
  for (const ParamSpec& spec : table) {
    try {
      entries_.push_back(Entry{&spec, parse_text(spec, spec.default_value), false, Origin{}});
    } catch (const Problem& problem) {
      throw std::logic_error(fmt::format("parameters.cpp: the default of '{}' is invalid: {}",
                                         spec.key, problem.what));
    }
  }
}

const Config::Entry& Config::entry(const std::string& key) const {
  const ParamSpec* spec = find_param(key);
  if (spec == nullptr) throw std::logic_error(fmt::format("Config: no key '{}' in the table", key));
  return entries_[static_cast<std::size_t>(spec - parameter_table().data())];
}

namespace {

template <class T>
const T& typed_value(const detail::ConfigValue& value, const ParamSpec& spec, const char* getter) {
  if (const T* typed = std::get_if<T>(&value)) return *typed;
  throw std::logic_error(
      fmt::format("Config::{}: key '{}' is of type {}", getter, spec.key, type_name(spec)));
}

}  // namespace

bool Config::get_bool(const std::string& key) const {
  const Entry& e = entry(key);
  return typed_value<bool>(e.value, *e.spec, "get_bool");
}

std::int64_t Config::get_int(const std::string& key) const {
  const Entry& e = entry(key);
  return typed_value<std::int64_t>(e.value, *e.spec, "get_int");
}

double Config::get_real(const std::string& key) const {
  const Entry& e = entry(key);
  return typed_value<double>(e.value, *e.spec, "get_real");
}

const std::string& Config::get_string(const std::string& key) const {
  const Entry& e = entry(key);
  return typed_value<std::string>(e.value, *e.spec, "get_string");
}

const std::vector<double>& Config::get_real_list(const std::string& key) const {
  const Entry& e = entry(key);
  return typed_value<std::vector<double>>(e.value, *e.spec, "get_real_list");
}

bool Config::is_set_by_user(const std::string& key) const { return entry(key).user_set; }

const Origin& Config::origin(const std::string& key) const { return entry(key).origin; }

void Config::assign(const ParamSpec& spec, detail::ConfigValue value, const Origin& origin) {
  Entry& e = entries_[static_cast<std::size_t>(&spec - parameter_table().data())];
  e.value = std::move(value);
  e.user_set = true;
  e.origin = origin;
}

void Config::set(const std::string& key, const std::string& value, const Origin& origin) {
  const ParamSpec* spec = find_param(key);
  if (spec == nullptr) reject_unknown(origin, key);
  try {
    assign(*spec, parse_text(*spec, value), origin);
  } catch (const Problem& problem) {
    reject(*spec, origin, problem.what);
  }
}

void Config::require(bool ok, const std::string& key, const std::string& message) const {
  if (ok) return;
  const Entry& e = entry(key);
  if (e.user_set) fail(e.origin, key, message);
  throw InputError(
      fmt::format("key '{}' (not set, default {}): {}", key, e.spec->default_value, message), {.key = key});
}

namespace detail {

// Reads one YAML file (and its base files) into a Config, keeping each key's position.
class ConfigReader {
 public:
  explicit ConfigReader(Config& config) : config_(config) {}

  // `included_from` is where the `base:` key naming this file was written (empty for the top).
  void read_file(const std::string& path, const Origin& included_from) {
    const auto refuse = [&](const std::string& what) {
      if (included_from.source.empty())
        throw InputError(fmt::format("cannot open '{}': {}", path, what), {.source = path});
      fail(included_from, "base",
           fmt::format("cannot open '{}': {}; allowed: a YAML file relative to this file", path, what));
    };
    // Only a regular file of bounded size is read: a folder would read as empty and a device such
    // as /dev/zero would never end.
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) refuse("no such file");
    if (std::filesystem::is_directory(status)) refuse("it is a folder, not a file");
    if (!std::filesystem::is_regular_file(status)) refuse("it is not a regular file (a device or a pipe?)");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) refuse("its size cannot be read: " + ec.message());
    if (size > kMaxConfigBytes) {
      refuse(fmt::format("it is {} bytes, more than a config file may hold ({} bytes)", size,
                         kMaxConfigBytes));
    }
    std::ifstream in(path);
    if (!in) refuse(std::strerror(errno));
    std::stringstream text;
    text << in.rdbuf();
    YAML::Node root;
    try {
      if (const int line = second_document_line(text.str()); line > 0) {
        throw InputError(fmt::format("{}: a second YAML document (after '---'); allowed: one document "
                                     "per config file (base: combines files)",
                                     Origin{path, line, 1}.where()),
                         {.source = path, .line = line, .column = 1});
      }
      root = YAML::Load(text.str());
    } catch (const YAML::Exception& e) {
      if (e.mark.is_null()) throw InputError(fmt::format("{}: YAML syntax error: {}", path, e.msg), {.source = path});
      const Origin at = origin_of(path, e.mark);
      throw InputError(fmt::format("{}: YAML syntax error: {}", at.where(), e.msg),
                       {.source = path, .line = at.line, .column = at.column});
    }
    if (root.IsNull()) {
      // Empty, or comments alone: all defaults. Text that YAML reads as nothing (yaml-cpp 0.7 reads
      // ",t" so) is no config.
      if (const int line = first_content_line(text.str()); line > 0) {
        throw InputError(fmt::format("{}: no map of keys here (YAML reads the file as empty)",
                                     Origin{path, line, 1}.where()),
                         {.source = path, .line = line, .column = 1});
      }
      return;
    }
    if (!root.IsMap()) {
      const Origin at = origin_of(path, root.Mark());
      throw InputError(fmt::format("{}: {} where a map of keys is expected at the top level", at.where(),
                                   describe(root)),
                       {.source = path, .line = at.line, .column = at.column});
    }

    const auto canonical = std::filesystem::weakly_canonical(path);
    for (const auto& open : reading_) {
      if (open == canonical) {
        fail(included_from, "base",
             fmt::format("'{}' is already being read, so the base files form a cycle; allowed: "
                         "a chain of base files that ends",
                         path));
      }
    }
    reading_.push_back(canonical);
    read_base(root, path);
    std::map<std::string, Origin> seen;
    read_map(root, "", path, seen);
    reading_.pop_back();
  }

 private:
  // Keys of the base file first, so that this file's keys override them.
  void read_base(const YAML::Node& root, const std::string& path) {
    for (auto it = root.begin(); it != root.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != "base") continue;
      const Origin origin = origin_of(path, it->first.Mark());
      if (!it->second.IsScalar() || it->second.Scalar().empty()) {
        fail(origin, "base",
             describe(it->second) + " where a file name is expected; allowed: a YAML file path "
                                    "relative to this file");
      }
      const auto base = std::filesystem::path(path).parent_path() / it->second.Scalar();
      read_file(base.string(), origin);
    }
  }

  void read_map(const YAML::Node& map, const std::string& prefix, const std::string& path,
                std::map<std::string, Origin>& seen) {
    std::map<std::string, int> names;  // of this map, with their lines: YAML keys are unique
    for (auto it = map.begin(); it != map.end(); ++it) {
      const Origin origin = origin_of(path, it->first.Mark());
      if (!it->first.IsScalar()) {
        throw InputError(fmt::format("{}: {} where a key name is expected", origin.where(),
                                     describe(it->first)),
                         {.source = origin.source, .line = origin.line, .column = origin.column});
      }
      const std::string& name = it->first.Scalar();
      if (const auto [first, added] = names.emplace(name, origin.line); !added) {
        fail(origin, prefix.empty() ? name : prefix + "." + name,
             fmt::format("written twice in the same map (first at line {}); allowed: once (merge "
                         "the two into one)",
                         first->second));
      }
      if (prefix.empty() && name == "base") continue;
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      if (const ParamSpec* spec = find_param(key)) {
        if (const auto first = seen.find(key); first != seen.end()) {
          fail(origin, key, fmt::format("set twice in this file (first at line {}); allowed: once",
                                        first->second.line));
        }
        seen.emplace(key, origin);
        try {
          config_.assign(*spec, parse_node(*spec, it->second), origin);
        } catch (const Problem& problem) {
          reject(*spec, origin, problem.what);
        }
      } else if (is_group(key)) {
        if (it->second.IsNull()) continue;
        if (!it->second.IsMap()) {
          fail(origin, key,
               fmt::format("{} where a section is expected; allowed: a map of the keys {}.*",
                           describe(it->second), key));
        }
        read_map(it->second, key, path, seen);
      } else {
        reject_unknown(origin, key);
      }
    }
  }

  Config& config_;
  std::vector<std::filesystem::path> reading_;  // the chain of files being read, to stop cycles
};

}  // namespace detail

void apply_override(Config& config, const std::string& assignment) {
  const Origin origin{"--set " + assignment};
  const auto equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw InputError(fmt::format("{}: expected KEY=VALUE, e.g. --set loading.velocity=0.05",
                                 origin.where()),
                     {.source = origin.source});
  }
  config.set(std::string(trim(std::string_view(assignment).substr(0, equals))),
             assignment.substr(equals + 1), origin);
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  Config config;
  detail::ConfigReader(config).read_file(path, Origin{});
  for (const std::string& assignment : overrides) apply_override(config, assignment);
  return config;
}

Config default_config(const std::vector<std::string>& overrides) {
  Config config;
  for (const std::string& assignment : overrides) apply_override(config, assignment);
  return config;
}

namespace {

// Shortest text that parses back to the same double.
std::string format_real(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string double_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool plain_safe(const std::string& text) {
  if (text.empty() || text == "null" || text == "Null" || text == "NULL") return false;
  for (const char c : text) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

std::string yaml_value(const Config& config, const ParamSpec& spec) {
  switch (spec.type) {
    case ParamType::boolean: return config.get_bool(spec.key) ? "true" : "false";
    case ParamType::integer: return fmt::format("{}", config.get_int(spec.key));
    case ParamType::real: return format_real(config.get_real(spec.key));
    case ParamType::string: return double_quoted(config.get_string(spec.key));
    case ParamType::choice: {
      const std::string& choice = config.get_string(spec.key);
      return plain_safe(choice) ? choice : double_quoted(choice);
    }
    case ParamType::real_list: {
      std::vector<std::string> items;
      for (const double v : config.get_real_list(spec.key)) items.push_back(format_real(v));
      return fmt::format("[{}]", fmt::join(items, ", "));
    }
  }
  return "";
}

// The dotted keys as a tree, each level in the order its names first appear in the table.
struct KeyTree {
  std::string name;
  const ParamSpec* spec = nullptr;  // set on leaves
  std::vector<KeyTree> children;
};

KeyTree key_tree() {
  KeyTree root;
  for (const ParamSpec& spec : parameter_table()) {
    KeyTree* node = &root;
    std::string_view rest = spec.key;
    for (auto dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
      const std::string_view group = rest.substr(0, dot);
      auto it = std::find_if(node->children.begin(), node->children.end(),
                             [&](const KeyTree& c) { return c.spec == nullptr && c.name == group; });
      if (it == node->children.end()) {
        node->children.push_back(KeyTree{std::string(group), nullptr, {}});
        it = node->children.end() - 1;
      }
      node = &*it;
      rest.remove_prefix(dot + 1);
    }
    node->children.push_back(KeyTree{std::string(rest), &spec, {}});
  }
  return root;
}

void write_tree(const Config& config, const KeyTree& node, const std::string& indent,
                bool with_docs, std::string& out) {
  for (const KeyTree& child : node.children) {
    if (child.spec != nullptr) {
      if (with_docs) {
        out += indent + "# " + child.spec->doc;
        if (!child.spec->unit.empty()) out += " [" + child.spec->unit + "]";
        out += "\n";
      }
      out += indent + child.name + ": " + yaml_value(config, *child.spec) + "\n";
    } else {
      if (with_docs && indent.empty()) out += "\n";
      out += indent + child.name + ":\n";
      write_tree(config, child, indent + "  ", with_docs, out);
    }
  }
}

std::string resolved_yaml(const Config& config, bool with_docs) {
  std::string out;
  if (with_docs) {
    out += "# demcp configuration, fully resolved: every key with the value in use.\n"
           "# Units are SI (docs/config.md lists every key).\n";
  }
  write_tree(config, key_tree(), "", with_docs, out);
  return out;
}

}  // namespace

std::string to_yaml(const Config& config) { return resolved_yaml(config, true); }

std::uint64_t config_hash(const Config& config) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64-bit offset basis and prime
  for (const char c : resolved_yaml(config, false)) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace demcp
