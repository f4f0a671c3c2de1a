// SPDX-License-Identifier: MIT
// demcp._core: the compiled half of the Python module (python/demcp/__init__.py is the other).
// demcp's errors become the package's exceptions: InputError (exit code 2 on the command line) is
// demcp.ConfigError, a ValueError carrying key, file, line and column; NumericalError (exit 3) is
// demcp.NumericalError.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "demcp/util/error.hpp"

namespace demcp::python {

std::vector<std::string> overrides_from(const std::optional<py::dict>& overrides) {
  std::vector<std::string> sets;
  if (!overrides) return sets;
  for (const auto& [key, value] : *overrides) {
    const std::string name = py::str(key);
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      text = "[";
      for (const auto& item : value) text += (text.size() > 1 ? ", " : "") + std::string(py::repr(item));
      text += "]";
    } else if (py::isinstance<py::str>(value)) {
      text = value.cast<std::string>();
    } else {
      text = py::repr(value);  // numbers: repr round-trips a float exactly
    }
    sets.push_back(name + "=" + text);
  }
  return sets;
}

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

int thread_request(const std::optional<int>& threads) {
  if (threads && *threads < 0) throw InputError("threads: " + std::to_string(*threads) + " is negative; allowed: None or >= 0");
  return threads.value_or(0);
}

}  // namespace demcp::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace demcp;
  m.doc() = "demcp's compiled core; import demcp, not this";
  m.def("version", [] { return std::string(DEMCP_VERSION); });
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const InputLocation& at = e.location();
      const py::object none = py::none();
      const py::object error = py::module_::import("demcp").attr("ConfigError")(
          e.what(), at.key.empty() ? none : py::str(at.key), at.source.empty() ? none : py::str(at.source),
          at.line > 0 ? py::int_(at.line) : none, at.column > 0 ? py::int_(at.column) : none);
      PyErr_SetObject(error.get_type().ptr(), error.ptr());
    } catch (const NumericalError& e) {
      PyErr_SetString(py::module_::import("demcp").attr("NumericalError").ptr(), e.what());
    }
  });
  python::bind_config(m);
  python::bind_tools(m);
  python::bind_simulation(m);
}
