#pragma once
// What the parts of the Python module share: the bind_* functions that
// module.cpp calls, the Model object of the Python API, and the keyword
// options every constructor of a Simulation takes.

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hamilton/input_load.hpp"
#include "hamilton/simulation.hpp"

namespace hamilton_python {

namespace py = pybind11;

/// A loaded model in Python. C++ Simulations take their Model by move; a
/// Python Model may be given to several Simulations, so the first one takes
/// the loaded model and each later one loads it again from its file or
/// text (loading is deterministic). A model with input loads is one
/// simulation's (the loads live in its System) and is not loaded again.
struct ModelSlot {
  std::optional<hamilton::Model> model;         ///< until a Simulation takes it
  std::function<hamilton::Model()> reload;      ///< from the same file or text
  std::vector<std::string> input_loads;         ///< names of the loads added
  std::shared_ptr<hamilton::Simulation> owner;  ///< keeps the loads alive once taken
  std::string name, description, source;        ///< of the model
  std::vector<std::string> bodies, joints;      ///< names, in model order
  hamilton::SimulationSettings settings;        ///< its `simulation:` block

  /// The model for a new Simulation (moved out the first time).
  hamilton::Model take();
};
using ModelHandle = std::shared_ptr<ModelSlot>;

/// A Model loaded by `load`, with `reload` doing the same again.
ModelHandle make_model(std::function<hamilton::Model()> load);

/// The body and joint names of a system, in model order (a joint: every
/// constraint that is not a body's own rows; with `with_coordinates` only
/// those that have joint coordinates, as joint_state() requires).
std::vector<std::string> body_names(const hamilton::System& system);
std::vector<std::string> joint_names(const hamilton::System& system, bool with_coordinates = false);

/// `base` with the keyword options a Python caller gave (scheme, dt,
/// energy_scale, energy_limit, step_reduction, max_halvings, rtol, atol,
/// cvode_method, ida_form, order, adaptive, project_velocities); an unknown
/// keyword is a TypeError.
hamilton::SimulationOptions options_with(hamilton::SimulationOptions base, const py::kwargs& kw,
                                         const std::vector<std::string>& also_allowed = {});

/// A new Simulation of `model` with the keyword options on top of the
/// model's own settings (`also_allowed`: keywords the caller handles).
std::shared_ptr<hamilton::Simulation> simulation_of(
    ModelSlot& model, const py::kwargs& kw, const std::vector<std::string>& also_allowed = {});

/// A Model for a path (str or os.PathLike) or the Model itself.
ModelHandle model_argument(const py::object& path_or_model);

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_values(py::module_& m);
void bind_simulation(py::module_& m);
void bind_trajectory(py::module_& m);

}  // namespace hamilton_python
