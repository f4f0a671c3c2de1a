// SPDX-License-Identifier: MIT
// The pieces of the Python module demcp._core, one function per concern, and what they share.
#pragma once
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcp::python {

namespace py = pybind11;

void bind_config(py::module_& m);      // Config, load_config, default_config
void bind_tools(py::module_& m);       // elastic, fit, bench
void bind_simulation(py::module_& m);  // Simulation and its array views

// A Python dict of overrides {"loading.velocity": 0.5, ...} as the command line's --set arguments
// ("loading.velocity=0.5"), so errors name them as the command line does.
std::vector<std::string> overrides_from(const std::optional<py::dict>& overrides);

// A JSON document as Python objects (through the json module: demcp's reports are JSON already).
py::object to_python(const nlohmann::json& j);

// The thread count a call asks for: None is 0, by the problem size as on the command line.
int thread_request(const std::optional<int>& threads);

}  // namespace demcp::python
