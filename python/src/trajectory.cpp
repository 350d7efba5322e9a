// hamilton._simulate: a whole run into numpy arrays, with no Python call per
// step. The run is Simulation::run() (the stepping of the command line's
// `run`) with an observer that appends every state to C++ buffers; the
// buffers become the arrays' memory at the end, without a copy.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>

#include "bindings.hpp"

namespace hamilton_python {

namespace {

using Buffer = std::vector<double>;

py::array_t<double> to_array(Buffer&& data, std::vector<py::ssize_t> shape) {
  auto* owned = new Buffer(std::move(data));
  const py::capsule free_it(owned, [](void* p) { delete static_cast<Buffer*>(p); });
  return py::array_t<double>(shape, owned->data(), free_it);
}

template <class V>
void append(Buffer& b, const V& values) {
  b.insert(b.end(), values.data(), values.data() + values.size());
}

struct JointSeries {
  std::string name;
  std::vector<std::string> coordinates;
  Buffer position, rate;
};

struct BodySeries {
  std::string name;
  Buffer position, orientation, quaternion, velocity, angular_velocity;
};

// Appends every state of a run (the initial one first) to the buffers.
class Recorder final : public hamilton::Observer {
 public:
  Recorder(const hamilton::Simulation& sim, const std::vector<std::string>& joints,
           const std::vector<std::string>& bodies, long rows)
      : sim_(sim) {
    for (const auto& name : joints) {
      JointSeries j{name, sim.joint_state(name).names, {}, {}};
      j.position.reserve(std::size_t(rows) * j.coordinates.size());
      j.rate.reserve(j.position.capacity());
      joints_.push_back(std::move(j));
    }
    for (const auto& name : bodies) {
      sim.body_state(name);  // an unknown name is an error before the run
      bodies_.push_back(BodySeries{name, {}, {}, {}, {}, {}});
    }
    const auto n = std::size_t(rows), nq = std::size_t(sim.system().coordinate_count());
    t.reserve(n);
    q.reserve(n * nq);
    v.reserve(n * nq);
    lam.reserve(n * std::size_t(sim.system().constraint_count()));
    for (Buffer* b : {&energy, &energy_change, &energy_projected_change, &energy_balance,
                      &position_error, &velocity_error})
      b->reserve(n);
  }

  void on_start(const hamilton::System&, const hamilton::State& s) override {
    hamilton::Sample first;
    first.energy = sim_.energy();
    first.position_error = sim_.position_residuals().lpNorm<Eigen::Infinity>();
    first.velocity_error = sim_.velocity_residuals().lpNorm<Eigen::Infinity>();
    record(s, first);
  }
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator&) override {
    record(s, sample);
  }

  Buffer t, q, v, lam, energy, energy_change, energy_projected_change, energy_balance,
      position_error, velocity_error;
  std::vector<JointSeries> joints_;
  std::vector<BodySeries> bodies_;

 private:
  void record(const hamilton::State& s, const hamilton::Sample& sample) {
    t.push_back(s.t);
    append(q, s.q);
    append(v, s.v);
    if (s.lambda.size() == sim_.system().constraint_count())
      append(lam, s.lambda);
    else
      lam.insert(lam.end(), std::size_t(sim_.system().constraint_count()), std::nan(""));
    energy.push_back(sample.energy);
    energy_change.push_back(sample.energy_change);
    energy_projected_change.push_back(sample.energy_projected_change);
    energy_balance.push_back(sample.balance);
    position_error.push_back(sample.position_error);
    velocity_error.push_back(sample.velocity_error);
    for (JointSeries& j : joints_) {
      const hamilton::JointState js = sim_.joint_state(j.name);
      append(j.position, js.position);
      append(j.rate, js.rate);
    }
    for (BodySeries& b : bodies_) {
      const hamilton::BodyState bs = sim_.body_state(b.name);
      append(b.position, bs.position);
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R = bs.orientation;  // numpy order
      append(b.orientation, R);
      const Eigen::Quaterniond quat(bs.orientation);
      append(b.quaternion, Eigen::Vector4d(quat.w(), quat.x(), quat.y(), quat.z()));
      append(b.velocity, bs.velocity);
      append(b.angular_velocity, bs.angular_velocity);
    }
  }
  const hamilton::Simulation& sim_;
};

// Names asked for: True (all that apply), False/None (none) or a list.
std::vector<std::string> names_asked(const py::object& asked, std::vector<std::string> all) {
  if (asked.is_none()) return {};
  if (py::isinstance<py::bool_>(asked)) return py::cast<bool>(asked) ? all : decltype(all){};
  return py::cast<std::vector<std::string>>(asked);
}

py::dict simulate(const py::object& path_or_model, const py::object& joints_asked,
                  const py::object& bodies_asked, const py::kwargs& kw) {
  const ModelHandle model = model_argument(path_or_model);
  const double duration =
      kw.contains("duration") ? py::cast<double>(kw["duration"]) : model->settings.duration;
  if (!(std::isfinite(duration) && duration > 0.0))
    throw py::value_error("simulate: duration must be a positive number of seconds");
  const std::shared_ptr<hamilton::Simulation> sim = simulation_of(*model, kw, {"duration"});

  const auto joints = names_asked(joints_asked, joint_names(sim->system(), true));
  const auto bodies = names_asked(bodies_asked, body_names(sim->system()));
  // Throws ModelError naming dt and duration when they cannot form a run.
  const long rows = hamilton::step_count(sim->options().dt, duration) + 1;
  Recorder rec(*sim, joints, bodies, rows);

  hamilton::RunResult result;
  double seconds = 0.0;
  {
    py::gil_scoped_release nogil;
    const auto start = std::chrono::steady_clock::now();
    result = sim->run(sim->time() + duration, &rec);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  const auto n = py::ssize_t(rec.t.size());
  const py::ssize_t nq = sim->system().coordinate_count(), m = sim->system().constraint_count();
  py::dict out;
  out["t"] = to_array(std::move(rec.t), {n});
  out["q"] = to_array(std::move(rec.q), {n, nq});
  out["v"] = to_array(std::move(rec.v), {n, nq});
  out["lam"] = to_array(std::move(rec.lam), {n, m});
  out["energy"] = to_array(std::move(rec.energy), {n});
  out["energy_change"] = to_array(std::move(rec.energy_change), {n});
  out["energy_projected_change"] = to_array(std::move(rec.energy_projected_change), {n});
  out["energy_balance"] = to_array(std::move(rec.energy_balance), {n});
  out["position_error"] = to_array(std::move(rec.position_error), {n});
  out["velocity_error"] = to_array(std::move(rec.velocity_error), {n});
  py::dict joint_arrays, body_arrays;
  for (JointSeries& j : rec.joints_) {
    const auto k = py::ssize_t(j.coordinates.size());
    joint_arrays[py::str(j.name)] =
        py::make_tuple(j.coordinates, to_array(std::move(j.position), {n, k}),
                       to_array(std::move(j.rate), {n, k}));
  }
  for (BodySeries& b : rec.bodies_)
    body_arrays[py::str(b.name)] = py::make_tuple(
        to_array(std::move(b.position), {n, 3}), to_array(std::move(b.orientation), {n, 3, 3}),
        to_array(std::move(b.quaternion), {n, 4}), to_array(std::move(b.velocity), {n, 3}),
        to_array(std::move(b.angular_velocity), {n, 3}));
  out["joints"] = joint_arrays;
  out["bodies"] = body_arrays;
  out["result"] = result;
  out["initial_energy"] = sim->initial_energy();
  out["coordinate_names"] = sim->system().coordinate_names();
  out["scheme"] = std::string(sim->scheme().name());
  out["dt"] = sim->options().dt;
  out["seconds"] = seconds;
  return out;
}

}  // namespace

void bind_trajectory(py::module_& m) {
  m.def("_simulate", &simulate, py::arg("path_or_model"), py::arg("joints") = false,
        py::arg("bodies") = false,
        "The arrays of hamilton.simulate() as a dict (use hamilton.simulate).");
}

}  // namespace hamilton_python
