// hamilton.Model (a loaded model, its names and settings), load_model,
// load_yaml_string, the host's InputLoad, and the keyword options of a
// Simulation.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>

#include "bindings.hpp"
#include "hamilton/errors.hpp"
#include "joints/joint_coordinates.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"

namespace hamilton_python {

namespace {

/// A load the host sets between steps, in a Model's System (input_load.hpp).
/// Holding the slot keeps the System, and so the load, alive.
struct InputLoadHandle {
  ModelHandle slot;
  hamilton::InputLoad* load;
};

const char* policy_name(hamilton::InconsistentPolicy p) {
  return p == hamilton::InconsistentPolicy::Project ? "project" : "refuse";
}

}  // namespace

hamilton::Model ModelSlot::take() {
  if (model) {
    hamilton::Model m = std::move(*model);
    model.reset();
    return m;
  }
  if (!input_loads.empty())
    throw hamilton::ModelError("model '" + name + "' has input loads (" + input_loads.front() +
                               ", ...) and is simulated already; load it again for another "
                               "Simulation");
  return reload();
}

std::vector<std::string> body_names(const hamilton::System& system) {
  std::vector<std::string> names;
  for (const auto& b : system.bodies()) names.push_back(b->name());
  return names;
}

std::vector<std::string> joint_names(const hamilton::System& system, bool with_coordinates) {
  std::vector<std::string> names;
  const auto& cs = system.constraints();
  for (std::size_t c = system.internal_constraint_count(); c < cs.size(); ++c) {
    const hamilton::JointCoordinates* jc = hamilton::joint_coordinates_of(*cs[c]);
    if (!with_coordinates || (jc && jc->joint_coordinate_count() > 0))
      names.push_back(cs[c]->name());
  }
  return names;
}

ModelHandle make_model(std::function<hamilton::Model()> load) {
  auto slot = std::make_shared<ModelSlot>();
  slot->model = load();
  const hamilton::Model& m = *slot->model;
  slot->reload = std::move(load);
  slot->name = m.name;
  slot->description = m.description;
  slot->source = m.source;
  slot->bodies = body_names(m.system);
  slot->joints = joint_names(m.system);
  slot->settings = m.simulation;
  return slot;
}

hamilton::SimulationOptions options_with(hamilton::SimulationOptions o, const py::kwargs& kw,
                                         const std::vector<std::string>& also_allowed) {
  for (const auto& [key_object, value] : kw) {
    const std::string key = py::cast<std::string>(key_object);
    if (key == "scheme") {
      o.scheme.name = py::cast<std::string>(value);
    } else if (key == "dt") {
      o.dt = py::cast<double>(value);
    } else if (key == "energy_scale") {
      o.energy_scale = py::cast<double>(value);
    } else if (key == "energy_limit") {
      o.energy_limit = py::cast<double>(value);
    } else if (key == "step_reduction") {
      o.step_reduction.enabled = py::cast<bool>(value);
    } else if (key == "max_halvings") {
      o.step_reduction.max_halvings = py::cast<int>(value);
    } else if (key == "rtol") {
      o.scheme.rtol = py::cast<std::optional<double>>(value);
    } else if (key == "atol") {
      o.scheme.atol = py::cast<std::optional<double>>(value);
    } else if (key == "cvode_method") {
      o.scheme.cvode_method = py::cast<std::string>(value);
    } else if (key == "ida_form") {
      o.scheme.ida_form = py::cast<std::string>(value);
    } else if (key == "order") {
      o.scheme.order = py::cast<std::optional<int>>(value);
    } else if (key == "adaptive") {
      o.scheme.adaptive = py::cast<bool>(value);
    } else if (key == "formulation") {
      o.scheme.formulation = py::cast<std::string>(value);
    } else if (key == "project_velocities") {
      o.project_velocities = py::cast<bool>(value);
    } else if (std::find(also_allowed.begin(), also_allowed.end(), key) == also_allowed.end()) {
      throw py::type_error(
          "unknown option '" + key +
          "' (options: scheme, dt, energy_scale, energy_limit, step_reduction, max_halvings, "
          "rtol, atol, cvode_method, ida_form, order, adaptive, formulation, "
          "project_velocities)");
    }
  }
  return o;
}

std::shared_ptr<hamilton::Simulation> simulation_of(ModelSlot& slot, const py::kwargs& kw,
                                                    const std::vector<std::string>& also_allowed) {
  hamilton::Model model = slot.take();
  const hamilton::SimulationOptions o =
      options_with(hamilton::Simulation::options_of(model), kw, also_allowed);
  auto sim = std::make_shared<hamilton::Simulation>(std::move(model), o);
  if (!slot.input_loads.empty()) slot.owner = sim;
  return sim;
}

ModelHandle model_argument(const py::object& path_or_model) {
  if (py::isinstance<ModelSlot>(path_or_model)) return py::cast<ModelHandle>(path_or_model);
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_or_model));
  return make_model([path] { return hamilton::load_model(path); });
}

void bind_model(py::module_& m) {
  py::class_<ModelSlot, ModelHandle>(m, "Model", R"doc(
A loaded model: its bodies, joints and `simulation:` settings. Give it to
Simulation(model, ...) or simulate(model, ...). The first Simulation takes
the loaded model; each later one loads it again from the same file or text.
Made by load_model(path) or load_yaml_string(text).)doc")
      .def_readonly("name", &ModelSlot::name, "The file's `name:` (or the file name).")
      .def_readonly("description", &ModelSlot::description, "The file's `description:`.")
      .def_readonly("source", &ModelSlot::source, "The file path, or the label of a string.")
      .def_readonly("bodies", &ModelSlot::bodies, "Body names, in model order.")
      .def_readonly("joints", &ModelSlot::joints,
                    "Joint names (every constraint that is not a body's own), in model order.")
      .def_property_readonly(
          "settings",
          [](const ModelSlot& s) {
            const hamilton::SimulationSettings& st = s.settings;
            py::dict d;
            d["scheme"] = st.scheme;
            d["dt"] = st.dt;
            d["duration"] = st.duration;
            d["energy_scale"] = st.energy_scale;
            d["initial_conditions"] = policy_name(st.initial_conditions);
            d["step_reduction"] = st.step_reduction.enabled;
            return d;
          },
          "The model's `simulation:` block as a dict (scheme, dt s, duration s, energy_scale J, "
          "initial_conditions, step_reduction).")
      .def(
          "add_input_load",
          [](const ModelHandle& slot, const std::string& name, const std::string& body,
             const hamilton::Vector3& point) {
            if (!slot->model)
              throw hamilton::ModelError("add_input_load('" + name + "'): model '" + slot->name +
                                         "' is in a Simulation already; add loads before");
            hamilton::System& system = slot->model->system;
            const hamilton::Body* b = system.find_body(body);
            if (!b)
              throw hamilton::ModelError("add_input_load('" + name + "'): no body named '" + body +
                                         "' in model '" + slot->name + "'");
            auto& load = static_cast<hamilton::InputLoad&>(
                system.add_force(std::make_unique<hamilton::InputLoad>(name, *b, point)));
            slot->input_loads.push_back(name);
            return InputLoadHandle{slot, &load};
          },
          py::arg("name"), py::arg("body"), py::arg("point") = hamilton::Vector3::Zero().eval(),
          R"doc(
Adds a load the host sets between steps (C++ InputLoad): a force at `point`
(m, body frame) of `body` and a torque on the body, world components, held
over each step. Starts at zero; set it with InputLoad.set(force, torque).
Add loads before the model is given to a Simulation; the model then belongs
to that one Simulation.)doc")
      .def("__repr__", [](const ModelSlot& s) {
        return "<hamilton.Model '" + s.name + "' from " + s.source + ": " +
               std::to_string(s.bodies.size()) + " bodies, " + std::to_string(s.joints.size()) +
               " joints>";
      });

  py::class_<InputLoadHandle>(m, "InputLoad", R"doc(
A force and torque the host applies to one body (C++ hamilton::InputLoad),
made by Model.add_input_load.)doc")
      .def_property_readonly("name", [](const InputLoadHandle& h) { return h.load->name(); })
      .def(
          "set",
          [](InputLoadHandle& h, const hamilton::Vector3& force, const hamilton::Vector3& torque) {
            h.load->set(force, torque);
          },
          py::arg("force"), py::arg("torque") = hamilton::Vector3::Zero().eval(),
          "Sets the force (N, world) and torque (N m, world) for the next steps; a torque on "
          "a particle is a ModelError.")
      .def_property_readonly(
          "force", [](const InputLoadHandle& h) { return h.load->force(); }, "N, world.")
      .def_property_readonly(
          "torque", [](const InputLoadHandle& h) { return h.load->torque(); }, "N m, world.");

  m.def(
      "load_model", [](const py::object& path) { return model_argument(path); }, py::arg("path"),
      R"doc(
Loads a model file: YAML (.yaml, .yml) or URDF (.urdf). Raises
ModelFileError naming the file, line and column.)doc");
  m.def(
      "load_yaml_string",
      [](const std::string& text, const std::string& source) {
        return make_model(
            [text, source] { return hamilton::load_yaml_model_from_string(text, source); });
      },
      py::arg("text"), py::arg("source") = "<string>", R"doc(
Loads a YAML model from a string; `source` stands for the file in error
messages (ModelFileError.file) and in Model.source.)doc");
}

}  // namespace hamilton_python
