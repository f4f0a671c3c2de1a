// SPDX-License-Identifier: MIT
// demcp.Simulation: a tensile run (simulation/tensile_simulation.hpp) that Python steps, reads and
// steers. Stepping releases the GIL and returns to Python every `kChunk` steps, so Ctrl-C raises
// KeyboardInterrupt between two steps with the state intact. The array properties are NumPy views of
// the engine's own arrays, read-only and without copies, valid until the next step (rewiring may
// grow the bond arrays).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>

#include "bindings.hpp"
#include "demcp/backend/threads.hpp"
#include "demcp/simulation/tensile_simulation.hpp"
#include "demcp/util/error.hpp"

namespace demcp::python {

namespace {

// Steps between two returns to Python while stepping: the check for a signal costs about a
// microsecond, a step of the smallest specimen tens of microseconds.
constexpr std::uint64_t kChunk = 100;

class Simulation {
 public:
  Simulation(const Config& config, const std::optional<std::string>& out, const std::optional<int>& threads, bool quiet)
      : threads_(thread_request(threads)) {
    sim_ = TensileSimulation::start(config, options(out.value_or(""), quiet));
  }

  static std::unique_ptr<Simulation> resume(const std::string& dir, const std::optional<int>& threads, bool quiet) {
    std::unique_ptr<Simulation> s(new Simulation(thread_request(threads)));
    s->sim_ = TensileSimulation::resume(dir, s->options("", quiet));
    if (s->sim_->at_step_limit()) s->finished_ = true;
    return s;
  }

  std::uint64_t step(std::uint64_t n) {
    TensileDriver& d = live_driver();
    std::uint64_t taken = 0;
    while (taken < n && !d.done()) {
      const std::uint64_t chunk = std::min(kChunk, n - taken);
      {
        py::gil_scoped_release released;
        threads::configure_threads(threads_, sim_->system().elements.size());
        taken += d.step(chunk);
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return taken;
  }

  py::object run(const std::optional<std::int64_t>& max_steps, std::uint64_t every, const py::object& callback) {
    if (every == 0) throw InputError("run: every must be at least 1");
    TensileDriver& d = live_driver();
    if (max_steps) d.limit_steps(*max_steps);
    while (!d.done()) {
      step(callback.is_none() ? std::numeric_limits<std::uint64_t>::max() : every);
      if (!callback.is_none() && !d.done() && py::bool_(callback(py::cast(this, py::return_value_policy::reference))))
        break;
    }
    return finish();
  }

  py::object finish() {
    TensileDriver& d = live_driver();
    // Ended before the test did: a step limit here, as --max-steps would have set it.
    if (!d.done()) d.limit_steps(static_cast<std::int64_t>(sim_->system().step));
    finished_ = true;
    d.finish();
    return to_python(d.summary());
  }

  py::dict record() { return row(driver().record()); }

  py::dict curve() {
    const auto& rows = driver().curve();
    py::dict columns;
    for (const StressStrainColumn& c : stress_strain_columns) {
      py::array_t<double> a(static_cast<py::ssize_t>(rows.size()));
      auto w = a.mutable_unchecked<1>();
      for (std::size_t k = 0; k < rows.size(); ++k) w(static_cast<py::ssize_t>(k)) = rows[k].*c.member;
      columns[c.name] = a;
    }
    return columns;
  }

  py::object summary() { return to_python(driver().summary()); }
  std::string checkpoint() { return live_driver().checkpoint().string(); }
  void turn_grips(double direction) { live_driver().turn_grips(direction); }
  bool done() { return finished_ || driver().done(); }
  const System& system() const { return sim_->system(); }
  const Config& config() const { return sim_->config(); }

 private:
  explicit Simulation(int threads) : threads_(threads) {}

  RunOptions options(const std::string& out, bool quiet) const {
    RunOptions o;
    o.out_dir = out;
    o.quiet = quiet;
    o.threads = threads_;
    o.config_source = "Python";
    return o;
  }

  // For reading: the record and summary stay readable after the run has finished.
  TensileDriver& driver() {
    if (sim_->at_step_limit())
      throw InputError("the resumed run was already at its step limit: there is no record to read");
    return sim_->driver();
  }
  // For stepping, checkpointing and finishing.
  TensileDriver& live_driver() {
    if (finished_) throw InputError("the simulation has finished (finish() or run() ended it); start a new one");
    return driver();
  }

  static py::dict row(const StressStrainRow& r) {
    py::dict d;
    for (const StressStrainColumn& c : stress_strain_columns) d[c.name] = r.*c.member;
    return d;
  }

  int threads_;
  bool finished_ = false;
  std::unique_ptr<TensileSimulation> sim_;
};

// A read-only view of `values` (n rows of `width` T's, or a flat array for width 1) kept alive by `owner`.
template <typename T, typename Stored>
py::array view(const std::vector<Stored>& values, py::ssize_t width, const py::object& owner) {
  static_assert(sizeof(Stored) % sizeof(T) == 0);
  const auto n = static_cast<py::ssize_t>(values.size());
  const auto* data = reinterpret_cast<const T*>(values.data());
  py::array a = width == 1 ? py::array_t<T>({n}, {static_cast<py::ssize_t>(sizeof(Stored))}, data, owner)
                           : py::array_t<T>({n, width}, {static_cast<py::ssize_t>(sizeof(Stored)),
                                                         static_cast<py::ssize_t>(sizeof(T))},
                                            data, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

template <typename T, typename Stored, typename Get>
void view_property(py::class_<Simulation>& c, const char* name, py::ssize_t width, Get get, const char* doc) {
  c.def_property_readonly(
      name, [get, width](py::object self) { return view<T, Stored>(get(self.cast<Simulation&>().system()), width, self); },
      doc);
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation> c(m, "Simulation",
                           "A tensile run, as demcp run does it, that Python steps: Simulation(config, out=None, "
                           "threads=None, quiet=True). Without out, nothing is written and the record stays in memory.");
  c.def(py::init<const Config&, const std::optional<std::string>&, const std::optional<int>&, bool>(),
        py::arg("config"), py::arg("out") = py::none(), py::arg("threads") = py::none(), py::arg("quiet") = true)
      .def_static("resume", &Simulation::resume, py::arg("dir"), py::arg("threads") = py::none(),
                  py::arg("quiet") = true, "The run in dir from its latest checkpoint (demcp run --resume dir)")
      .def("step", &Simulation::step, py::arg("n") = 1,
           "Up to n time steps with their records, frames and checkpoints; fewer when the test ends. Returns the "
           "steps taken")
      .def("run", &Simulation::run, py::arg("max_steps") = py::none(), py::arg("every") = 100,
           py::arg("callback") = py::none(),
           "Steps to the end of the test (or to step max_steps, as --max-steps), calling callback(sim) every `every` "
           "steps; a true return value stops the run there. Then finishes it and returns the summary")
      .def("finish", &Simulation::finish,
           "Ends the run as demcp run does (last record and frame, closing checkpoint, summary.json, plot) and "
           "returns the summary")
      .def("turn_grips", &Simulation::turn_grips, py::arg("direction"),
           "From now on the grips move at direction x their speed: 1 pulls, 0 holds, -1 pushes back (blended "
           "over the start-up ramp's time, so no stress wave starts); it travels in checkpoints")
      .def("record", &Simulation::record, "The latest row of the stress-strain record, as a dict")
      .def("curve", &Simulation::curve, "Every row of the record so far: a dict of NumPy arrays by column")
      .def("summary", &Simulation::summary, "summary.json's figures as they stand now")
      .def("checkpoint", &Simulation::checkpoint, "Writes a checkpoint now; returns its path (needs out)")
      .def_property_readonly("done", &Simulation::done, "Whether the test has ended (or the run was finished)")
      .def_property_readonly("config", &Simulation::config, "The run's configuration")
      .def_property_readonly("step_number", [](const Simulation& s) { return s.system().step; })
      .def_property_readonly("time", [](const Simulation& s) { return s.system().time; }, "Simulated time (s)")
      .def_property_readonly("dt", [](const Simulation& s) { return s.system().dt; }, "Time step (s)");
  view_property<double, Vec3>(c, "positions", 3, [](const System& s) -> auto& { return s.elements.x; },
                              "Element centres (m), n x 3");
  view_property<double, Vec3>(c, "velocities", 3, [](const System& s) -> auto& { return s.elements.v; },
                              "Element velocities (m/s), n x 3");
  view_property<double, Vec3>(c, "forces", 3, [](const System& s) -> auto& { return s.elements.force; },
                              "Resultant force on each element at the last evaluation (N), n x 3");
  view_property<double, double>(c, "radii", 1, [](const System& s) -> auto& { return s.elements.radius; },
                                "Element radii (m)");
  view_property<std::int32_t, std::int32_t>(c, "grain", 1, [](const System& s) -> auto& { return s.elements.grain; },
                                            "Grain of each element");
  view_property<std::uint32_t, std::uint32_t>(c, "bond_i", 1, [](const System& s) -> auto& { return s.bonds.i; },
                                              "First element of each bond");
  view_property<std::uint32_t, std::uint32_t>(c, "bond_j", 1, [](const System& s) -> auto& { return s.bonds.j; },
                                              "Second element of each bond (bond_i < bond_j)");
  view_property<std::uint8_t, BondState>(c, "bond_state", 1, [](const System& s) -> auto& { return s.bonds.state; },
                                         "0 intact, 1 failed");
  view_property<std::uint16_t, std::uint16_t>(c, "bond_times_reformed", 1,
                                              [](const System& s) -> auto& { return s.bonds.times_reformed; },
                                              "How often each bond has re-formed");
  view_property<double, Vec3>(c, "bond_forces", 3, [](const System& s) -> auto& { return s.bonds.force_j; },
                              "Force of each bond on its second element at the last evaluation (N), m x 3");
}

}  // namespace demcp::python
