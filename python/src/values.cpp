// The values the Python API passes: State (numpy arrays), step and run
// results, body and joint states, joint reactions, consistency reports and
// run samples, with the C++ facade's field names (`lambda` is `lam`).

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <sstream>

#include "bindings.hpp"

namespace hamilton_python {

namespace {

hamilton::Vector vector_or_empty(const std::optional<hamilton::Vector>& v) {
  return v ? *v : hamilton::Vector();
}

// A read-write Eigen member as a writable numpy view into the object (with
// def_readwrite the view would be read-only), assignable as a whole.
template <class Class, class T>
void member_view(py::class_<Class>& c, const char* name, T Class::*member, const char* doc) {
  c.def_property(
      name, [member](Class& o) -> T& { return o.*member; },
      [member](Class& o, const T& value) { o.*member = value; },
      py::return_value_policy::reference_internal, doc);
}

}  // namespace

void bind_values(py::module_& m) {
  py::enum_<hamilton::StepStatus>(m, "StepStatus", "Why a step ended (Ok when it succeeded).")
      .value("Ok", hamilton::StepStatus::Ok)
      .value("NotConverged", hamilton::StepStatus::NotConverged)
      .value("Diverged", hamilton::StepStatus::Diverged)
      .value("Singular", hamilton::StepStatus::Singular)
      .value("NonFinite", hamilton::StepStatus::NonFinite)
      .value("SolverError", hamilton::StepStatus::SolverError)
      .value("ContactReached", hamilton::StepStatus::ContactReached)
      .def("__str__", [](hamilton::StepStatus s) { return hamilton::to_string(s); });

  py::class_<hamilton::State> state(m, "State", R"doc(
A state of the whole system in its coordinates: t (s), q (m, or 1 for a
rigid body's directors), v (their rates), lam (the constraint multipliers of
the last step; C++ State::lambda). The arrays are views into this State:
s.q[0] = 1.0 changes it.)doc");
  state
      .def(
          py::init([](double t, const std::optional<hamilton::Vector>& q,
                      const std::optional<hamilton::Vector>& v,
                      const std::optional<hamilton::Vector>& lam) {
            return hamilton::State{t, vector_or_empty(q), vector_or_empty(v), vector_or_empty(lam)};
          }),
          py::arg("t") = 0.0, py::arg("q") = py::none(), py::arg("v") = py::none(),
          py::arg("lam") = py::none())
      .def_readwrite("t", &hamilton::State::t, "s")
      .def(
          "copy", [](const hamilton::State& s) { return s; }, "An independent copy.")
      .def("__repr__", [](const hamilton::State& s) {
        std::ostringstream o;
        o << "<hamilton.State t=" << s.t << " s, " << s.q.size() << " coordinates, "
          << s.lambda.size() << " multipliers>";
        return o.str();
      });
  member_view(state, "q", &hamilton::State::q, "Generalized coordinates (numpy view).");
  member_view(state, "v", &hamilton::State::v, "Their rates (numpy view).");
  member_view(state, "lam", &hamilton::State::lambda, "Constraint multipliers (C++ lambda).");

  py::class_<hamilton::StepResult>(m, "StepResult", R"doc(
The outcome of step() or of the last step of run(): ok, or why not. A
failed step is a result, not an exception; `reason` is the line the command
line prints.)doc")
      .def_readonly("status", &hamilton::StepResult::status)
      .def_readonly("reason", &hamilton::StepResult::reason,
                    "Empty when ok; otherwise the one-line reason.")
      .def_readonly("newton_iterations", &hamilton::StepResult::newton_iterations,
                    "Linear solves of the step (0 for SUNDIALS).")
      .def_readonly("step_reductions", &hamilton::StepResult::step_reductions,
                    "Halvings during this step (step_reduction on).")
      .def_property_readonly("ok", &hamilton::StepResult::ok, "True when the step succeeded.")
      .def("__bool__", &hamilton::StepResult::ok)
      .def("__repr__", [](const hamilton::StepResult& r) {
        return r.ok() ? std::string("<hamilton.StepResult ok>")
                      : "<hamilton.StepResult " + std::string(hamilton::to_string(r.status)) +
                            ": " + r.reason + ">";
      });

  py::class_<hamilton::RunResult>(m, "RunResult", "The outcome of run().")
      .def_readonly("last", &hamilton::RunResult::last,
                    "The last step: ok, or the failure that ended the run.")
      .def_readonly("steps", &hamilton::RunResult::steps, "Steps completed by this call.")
      .def_property_readonly("completed", &hamilton::RunResult::completed,
                             "True when the run reached t_end.")
      .def("__repr__", [](const hamilton::RunResult& r) {
        return "<hamilton.RunResult " + std::string(r.completed() ? "completed" : "failed") + ", " +
               std::to_string(r.steps) + " steps" +
               (r.completed() ? std::string() : ": " + r.last.reason) + ">";
      });

  py::class_<hamilton::BodyState> body(m, "BodyState", R"doc(
A body's pose and velocity, world coordinates: of its body frame's origin
for a rigid body; of the particle for a particle (orientation identity, no
angular velocity).)doc");
  member_view(body, "position", &hamilton::BodyState::position, "m, world (3,)");
  member_view(body, "orientation", &hamilton::BodyState::orientation,
              "3x3; columns: the body axes in world");
  member_view(body, "velocity", &hamilton::BodyState::velocity, "m/s, world (3,)");
  member_view(body, "angular_velocity", &hamilton::BodyState::angular_velocity,
              "rad/s, world (3,)");
  body.def(py::init<>())
      .def_property_readonly(
          "quaternion",
          [](const hamilton::BodyState& b) {
            const Eigen::Quaterniond q(b.orientation);
            return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
          },
          "The orientation as a unit quaternion (w, x, y, z), scalar first as in MuJoCo.");

  py::class_<hamilton::JointState> joint(m, "JointState", R"doc(
A joint's own coordinates (a revolute joint's angle, a prismatic joint's
displacement, ...) and their rates.)doc");
  member_view(joint, "position", &hamilton::JointState::position, "rad or m");
  member_view(joint, "rate", &hamilton::JointState::rate, "rad/s or m/s");
  joint
      .def(py::init([](const std::optional<hamilton::Vector>& position,
                       const std::optional<hamilton::Vector>& rate) {
             return hamilton::JointState{{}, vector_or_empty(position), vector_or_empty(rate)};
           }),
           py::arg("position") = py::none(), py::arg("rate") = py::none())
      .def_readwrite("names", &hamilton::JointState::names, "e.g. ['angle']")
      .def("__repr__", [](const hamilton::JointState& s) {
        std::ostringstream o;
        o << "<hamilton.JointState";
        for (std::size_t i = 0; i < s.names.size(); ++i)
          o << " " << s.names[i] << "=" << s.position[Eigen::Index(i)] << " ("
            << s.rate[Eigen::Index(i)] << "/s)";
        o << ">";
        return o.str();
      });

  py::class_<hamilton::JointReaction>(m, "JointReaction", R"doc(
The wrench a joint exerts ON one of its bodies: a frame joint on B at the
origin of its joint frame (on A when B is the world), components in the
joint frame's axes and in world; point_on_surface on its body about the
centre of mass, world axes. Force N, torque N m about `point`.)doc")
      .def_readonly("joint", &hamilton::JointReaction::joint)
      .def_readonly("body", &hamilton::JointReaction::body, "The body the wrench acts on.")
      .def_readonly("point", &hamilton::JointReaction::point, "m, world")
      .def_readonly("axes", &hamilton::JointReaction::axes,
                    "3x3; columns: the reporting frame's axes in world")
      .def_readonly("force", &hamilton::JointReaction::force, "N, in `axes`")
      .def_readonly("torque", &hamilton::JointReaction::torque, "N m, in `axes`")
      .def_readonly("force_world", &hamilton::JointReaction::force_world, "N, world")
      .def_readonly("torque_world", &hamilton::JointReaction::torque_world, "N m, world")
      .def("force_magnitude", &hamilton::JointReaction::force_magnitude, "|force|, N");

  py::class_<hamilton::ConsistencyReport>(m, "ConsistencyReport",
                                          "What making a state consistent did.")
      .def_readonly("position_residual_before",
                    &hamilton::ConsistencyReport::position_residual_before, "max |g| as given")
      .def_readonly("velocity_residual_before",
                    &hamilton::ConsistencyReport::velocity_residual_before,
                    "max |G v + g_t| as given")
      .def_readonly("position_moved", &hamilton::ConsistencyReport::position_moved,
                    "max |dq| over the given coordinates")
      .def_readonly("velocity_moved", &hamilton::ConsistencyReport::velocity_moved,
                    "max |dv| over the given rates")
      .def_readonly("iterations", &hamilton::ConsistencyReport::iterations)
      .def("moved_given_values", &hamilton::ConsistencyReport::moved_given_values);

  py::class_<hamilton::Sample>(m, "Sample", "One state's diagnostics, as run()'s observer sees.")
      .def_readonly("energy", &hamilton::Sample::energy, "E = T + V, J")
      .def_readonly("energy_change", &hamilton::Sample::energy_change, "(E - E0) / energy scale")
      .def_readonly("energy_projected_change", &hamilton::Sample::energy_projected_change,
                    "the same with v projected onto the velocity constraint")
      .def_readonly("position_error", &hamilton::Sample::position_error, "max |g|")
      .def_readonly("velocity_error", &hamilton::Sample::velocity_error, "max |G v + g_t|")
      .def_readonly("dissipated", &hamilton::Sample::dissipated,
                    "J since the start, taken out by dampers, drag, friction, impacts")
      .def_readonly("supplied", &hamilton::Sample::supplied,
                    "J since the start, the work of loads and drives")
      .def_readonly("balance", &hamilton::Sample::balance,
                    "(E - E0 + dissipated - supplied) / energy scale: round-off for endpoint");
}

}  // namespace hamilton_python
