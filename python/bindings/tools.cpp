// SPDX-License-Identifier: MIT
// demcp.elastic, demcp.fit, demcp.bench: the command line's measurements, returning what its JSON
// files hold (stiffness.json, fit.json, bench --json) as Python objects; nothing is written.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/config/config.hpp"
#include "demcp/simulation/bench.hpp"
#include "demcp/simulation/calibration.hpp"
#include "demcp/util/error.hpp"

namespace demcp::python {

namespace {

py::tuple elastic(const Config& config, const std::optional<int>& threads, bool check_stability) {
  threads::configure_threads(thread_request(threads));
  ElasticReport r;
  {
    py::gil_scoped_release released;
    r = elastic_report(config, check_stability);
  }
  py::array_t<double> C({6, 6});
  auto c = C.mutable_unchecked<2>();
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) c(a, b) = r.C_sample(a, b);
  return py::make_tuple(C, to_python(nlohmann::json::parse(stiffness_json(r))));
}

py::object fit(const std::optional<std::string>& material, const std::optional<std::array<double, 3>>& constants,
               const std::string& model, const std::optional<Config>& base, const std::optional<int>& threads) {
  if (material.has_value() == constants.has_value())
    throw InputError("fit: give material='id' (data/cubic_elastic_constants.csv) or constants=(C11, C12, C44) in Pa, "
                     "not both");
  if (model != "pair" && model != "manybody")
    throw InputError("fit: model '" + model + "'; allowed: pair or manybody");
  const CubicTarget target = material ? material_constants(*material)
                                      : CubicTarget{(*constants)[0], (*constants)[1], (*constants)[2]};
  require_valid_target(target);
  threads::configure_threads(thread_request(threads));
  const Config config = base.value_or(default_config({}));
  FitResult r;
  {
    py::gil_scoped_release released;
    r = model == "manybody" ? fit_manybody_model(target, config) : fit_pair_model(target, config);
  }
  return to_python(nlohmann::json::parse(fit_json(r)));
}

py::object bench(std::size_t elements, int steps, const std::optional<int>& threads, bool manybody, std::uint64_t seed) {
  if (elements == 0 || steps <= 0) throw InputError("bench: elements and steps must be positive");
  BenchOptions o{.elements = elements, .steps = steps, .threads = thread_request(threads), .seed = seed, .manybody = manybody};
  BenchResult r;
  {
    py::gil_scoped_release released;
    r = run_bench(o);
  }
  return to_python(nlohmann::json::parse(bench_json(r)));
}

}  // namespace

void bind_tools(py::module_& m) {
  m.def("elastic", &elastic, py::arg("config"), py::arg("threads") = py::none(), py::arg("check_stability") = false,
        "The 6x6 stiffness of the config's material on a periodic cell (demcp elastic): (C in Pa, sample frame, as "
        "a NumPy array; the report stiffness.json holds, as a dict)");
  m.def("fit", &fit, py::kw_only(), py::arg("material") = py::none(), py::arg("constants") = py::none(),
        py::arg("model") = "pair", py::arg("config") = py::none(), py::arg("threads") = py::none(),
        "Calibrate the bonds to cubic constants (demcp fit): material id or constants (C11, C12, C44) in Pa; "
        "returns what fit.json holds, including the config settings the fit found");
  m.def("bench", &bench, py::kw_only(), py::arg("elements") = 50000, py::arg("steps") = 200,
        py::arg("threads") = py::none(), py::arg("manybody") = false, py::arg("seed") = 1,
        "Time the standard problem (demcp bench): returns what bench --json prints");
}

}  // namespace demcp::python
