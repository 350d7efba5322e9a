// hamilton.Simulation: the C++ facade (hamilton/simulation.hpp) with its
// names in snake_case. The GIL is released while the library steps (step,
// run), so Simulations in several Python threads run in parallel; an
// observer of run() is called with the GIL held again.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "hamilton/errors.hpp"

namespace hamilton_python {

namespace {

using SimulationPtr = std::shared_ptr<hamilton::Simulation>;

hamilton::InconsistentPolicy policy_of(const std::string& name) {
  if (name == "project") return hamilton::InconsistentPolicy::Project;
  if (name == "refuse") return hamilton::InconsistentPolicy::Refuse;
  throw py::value_error("policy must be 'project' or 'refuse', not '" + name + "'");
}

// A Python callable as run()'s observer: called as f(state, sample) after
// every step; f.on_start(state) first when it has that method. Ctrl-C
// between steps stops the run with KeyboardInterrupt.
class PythonObserver final : public hamilton::Observer {
 public:
  explicit PythonObserver(py::object f) : f_(std::move(f)) {
    if (py::hasattr(f_, "on_start")) on_start_ = f_.attr("on_start");
    if (py::hasattr(f_, "on_step")) f_ = f_.attr("on_step");
  }
  void on_start(const hamilton::System&, const hamilton::State& s) override {
    py::gil_scoped_acquire gil;
    if (on_start_) on_start_(s);
  }
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator&) override {
    py::gil_scoped_acquire gil;
    f_(s, sample);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

 private:
  py::object f_, on_start_;
};

hamilton::Vector as_vector(const py::object& x) {
  if (x.is_none()) return {};
  const py::array_t<double> a = py::module_::import("numpy").attr("atleast_1d")(
      py::module_::import("numpy").attr("asarray")(x, "float64"));
  return py::cast<hamilton::Vector>(a.attr("ravel")());
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<hamilton::Simulation, SimulationPtr>(m, "Simulation", R"doc(
A model and a scheme behind one object (C++ hamilton::Simulation): step it,
read and set its state, energy, residuals, body and joint states and joint
reactions between steps. Failed steps are results (StepResult.reason is
the command line's line); bad input raises ModelError / ModelFileError.

Options (keywords, default: the model's `simulation:` block): scheme
('endpoint', 'midpoint', 'implicit', 'cvode', 'ida'), dt (s), energy_scale
(J), energy_limit (relative; 0: none), step_reduction (bool), max_halvings,
rtol, atol, cvode_method ('adams', 'bdf'), ida_form ('index2', 'ggl'),
order (endpoint: 2, 4, 6 or 8), adaptive (endpoint: bool, with rtol/atol),
formulation (endpoint: 'auto', 'augmented', 'reduced'), project_velocities (bool).)doc")
      .def(
          py::init([](ModelSlot& model, const py::kwargs& kw) { return simulation_of(model, kw); }),
          py::arg("model"), "A Simulation of a loaded Model, with keyword options.")
      .def_static(
          "load",
          [](const py::object& path, const py::kwargs& kw) {
            return simulation_of(*model_argument(path), kw);
          },
          py::arg("path"),
          "Loads a YAML (.yaml, .yml) or URDF (.urdf) file; raises ModelFileError. Keyword "
          "options as for Simulation(model).")
      .def(
          "step", [](hamilton::Simulation& s) { return s.step(); },
          py::call_guard<py::gil_scoped_release>(), "Advances by dt seconds; a StepResult.")
      .def(
          "step", [](hamilton::Simulation& s, double h) { return s.step(h); }, py::arg("h"),
          py::call_guard<py::gil_scoped_release>(),
          "Advances by h seconds (h > 0); with step_reduction a failed step is retried in "
          "sub-steps, as the command line's `run` does.")
      .def(
          "run",
          [](hamilton::Simulation& s, double t_end, const py::object& observer) {
            if (observer.is_none()) {
              py::gil_scoped_release nogil;
              return s.run(t_end);
            }
            PythonObserver o(observer);
            py::gil_scoped_release nogil;
            return s.run(t_end, &o);
          },
          py::arg("t_end"), py::arg("observer") = py::none(), R"doc(
Steps of dt until time() == t_end (s; the last step lands on it), stopping
at the first failed step; a RunResult (completed, steps, last.reason). An
observer is called as observer(state, sample) after every step (and
observer.on_start(state) first, if it has that method).)doc")
      .def("time", &hamilton::Simulation::time, "s, the time of the current state.")
      .def("steps", &hamilton::Simulation::steps,
           "Steps completed since construction or the last set_state().")
      .def_property_readonly(
          "state", [](const hamilton::Simulation& s) { return s.state(); },
          "A copy of the current State (t, q, v, lam).")
      .def(
          "set_state",
          [](hamilton::Simulation& s, const hamilton::State& state, const std::string& policy) {
            return s.set_state(state, policy_of(policy));
          },
          py::arg("state"), py::arg("policy") = "project", R"doc(
Replaces the state (t, q, v; lam is recomputed), made consistent with the
constraints ('project': moved, M-weighted; 'refuse': ModelError if off them);
restarts the scheme and the energy reference. A ConsistencyReport.)doc")
      .def("energy", &hamilton::Simulation::energy, "J, T + V of the current state.")
      .def("initial_energy", &hamilton::Simulation::initial_energy,
           "J, at construction or the last set_state().")
      .def("energy_change", &hamilton::Simulation::energy_change,
           "(E - E0) / energy scale: the relative energy change.")
      .def("energy_balance", &hamilton::Simulation::energy_balance,
           "(E - E0 + dissipated - supplied) / energy scale since the last restart: the "
           "energy no work accounts for (round-off for the endpoint schemes).")
      .def("position_residuals", &hamilton::Simulation::position_residuals,
           "g(q, t) per constraint row (numpy; m for point rows).")
      .def("velocity_residuals", &hamilton::Simulation::velocity_residuals,
           "G v + g_t per row (numpy; m/s for point rows).")
      .def("body_state", &hamilton::Simulation::body_state, py::arg("name"),
           "Pose and velocity of a body, world (BodyState); ModelError for an unknown name.")
      .def("set_body_state", &hamilton::Simulation::set_body_state, py::arg("state"),
           py::arg("name"), py::arg("body_state"),
           "Writes a body's pose and velocity into `state` (for set_state()).")
      .def("joint_state", &hamilton::Simulation::joint_state, py::arg("name"),
           "Coordinates and rates of a joint (JointState).")
      .def(
          "set_joint_state",
          [](hamilton::Simulation& s, const std::string& name, const py::object& position,
             const py::object& rate) {
            if (py::isinstance<hamilton::JointState>(position) && rate.is_none())
              return s.set_joint_state(name, py::cast<hamilton::JointState>(position));
            return s.set_joint_state(
                name, hamilton::JointState{{}, as_vector(position), as_vector(rate)});
          },
          py::arg("name"), py::arg("position") = py::none(), py::arg("rate") = py::none(),
          R"doc(
Moves the system to joint `name`'s coordinates (rad or m) and rates (rad/s
or m/s): a JointState, or position= and rate= (a number or an array, one
entry per coordinate; None: not held). The other joints follow (M-weighted
least change); the scheme and the energy reference restart. ModelError
naming the joint when it cannot be done; the state is then unchanged.)doc")
      .def("set_joint_states", &hamilton::Simulation::set_joint_states, py::arg("joints"),
           "The same for several joints at once: {name: JointState}, all held together.")
      .def("reactions", &hamilton::Simulation::reactions,
           "The wrench every joint transmits (list of JointReaction), from the last step.")
      .def("reaction", &hamilton::Simulation::reaction, py::arg("joint"),
           "The wrench joint `joint` transmits (JointReaction).")
      .def_property_readonly(
          "name", [](const hamilton::Simulation& s) { return s.model().name; }, "Model name.")
      .def_property_readonly(
          "source", [](const hamilton::Simulation& s) { return s.model().source; },
          "Model file (or string label).")
      .def_property_readonly(
          "bodies", [](const hamilton::Simulation& s) { return body_names(s.system()); },
          "Body names, in model order.")
      .def_property_readonly(
          "joints", [](const hamilton::Simulation& s) { return joint_names(s.system()); },
          "Joint names, in model order.")
      .def_property_readonly(
          "dt", [](const hamilton::Simulation& s) { return s.options().dt; },
          "s, the step of step() and run().")
      .def_property_readonly(
          "scheme", [](const hamilton::Simulation& s) { return std::string(s.scheme().name()); },
          "The scheme's name.")
      .def_property_readonly(
          "scheme_description",
          [](const hamilton::Simulation& s) { return s.scheme().description(); },
          "The scheme in words, as the command line prints it.")
      .def("__repr__", [](const hamilton::Simulation& s) {
        return "<hamilton.Simulation '" + s.model().name + "' (" + std::string(s.scheme().name()) +
               ") at t = " + std::to_string(s.time()) + " s>";
      });
}

}  // namespace hamilton_python
