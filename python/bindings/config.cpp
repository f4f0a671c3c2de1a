// SPDX-License-Identifier: MIT
// demcp.Config: the resolved configuration, read-only, printed as the resolved YAML that a run writes
// as its config.yaml; changed only through overrides, which are checked as --set arguments are.
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "bindings.hpp"
#include "demcp/config/config.hpp"
#include "demcp/config/schema.hpp"
#include "demcp/util/error.hpp"

namespace demcp::python {

namespace {

const ParamSpec& spec_of(const std::string& key) {
  const ParamSpec* spec = find_param(key);
  if (spec == nullptr) {
    const std::string near = closest_key(key);
    throw InputError(fmt::format("key '{}': not a key of the configuration{}", key,
                                 near.empty() ? std::string() : "; did you mean '" + near + "'?"),
                     {.key = key});
  }
  return *spec;
}

py::object value_of(const Config& c, const std::string& key) {
  switch (spec_of(key).type) {
    case ParamType::boolean: return py::bool_(c.get_bool(key));
    case ParamType::integer: return py::int_(c.get_int(key));
    case ParamType::real: return py::float_(c.get_real(key));
    case ParamType::string:
    case ParamType::choice: return py::str(c.get_string(key));
    case ParamType::real_list: return py::cast(c.get_real_list(key));
  }
  return py::none();
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<Config>(m, "Config",
                     "A resolved configuration: every key with its value, defaults filled in. "
                     "Make one with load_config or default_config.")
      .def("__getitem__", &value_of, py::arg("key"), "The value of a dotted key, e.g. c['loading.velocity']")
      .def("__contains__", [](const Config&, const std::string& key) { return find_param(key) != nullptr; })
      .def("keys",
           [](const Config&) {
             std::vector<std::string> keys;
             for (const ParamSpec& spec : parameter_table()) keys.push_back(spec.key);
             return keys;
           })
      .def("where", [](const Config& c, const std::string& key) { return c.origin(spec_of(key).key).where(); },
           py::arg("key"), "Where the key's value came from: 'file.yaml:3:5', '--set KEY=VALUE' or 'default'")
      .def(
          "with_overrides",
          [](const Config& c, const py::dict& overrides) {
            Config copy = c;
            for (const std::string& assignment : overrides_from(overrides)) apply_override(copy, assignment);
            return copy;
          },
          py::arg("overrides"), "A copy with {key: value} overrides applied, checked as --set arguments are")
      .def("to_yaml", &to_yaml, "The resolved YAML, with each key's doc and unit as a comment")
      .def("hash", &config_hash, "FNV-1a of the resolved values: equal for equal configurations")
      .def("__str__", &to_yaml)
      .def("__repr__", [](const Config& c) { return fmt::format("<demcp.Config '{}'>", c.get_string("name")); })
      .def("__eq__", [](const Config& a, const Config& b) { return config_hash(a) == config_hash(b); });

  m.def(
      "load_config",
      [](const std::string& path, const std::optional<py::dict>& overrides) {
        return load_config(path, overrides_from(overrides));
      },
      py::arg("path"), py::arg("overrides") = py::none(),
      "A YAML config file with {key: value} overrides on top (as demcp run CONFIG --set KEY=VALUE)");
  m.def(
      "default_config", [](const std::optional<py::dict>& overrides) { return default_config(overrides_from(overrides)); },
      py::arg("overrides") = py::none(), "The built-in default run's configuration with {key: value} overrides");
}

}  // namespace demcp::python
