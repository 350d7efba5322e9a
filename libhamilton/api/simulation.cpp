#include "hamilton/simulation.hpp"

#include <cmath>
#include <sstream>

#include "bodies/particle.hpp"
#include "bodies/rigid_body.hpp"
#include "effects/joint_targets.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/step_failure.hpp"
#include "joints/joint_coordinates.hpp"
#include "model/load_model.hpp"

namespace hamilton {

struct Simulation::Impl {
  Model model;
  SimulationOptions options;
  std::unique_ptr<Scheme> scheme;
  std::unique_ptr<MetricsAccumulator> metrics;
  std::unique_ptr<IntervalStepper> stepper;      // the same stepping as simulate()
  std::unique_ptr<VelocityProjector> projector;  // project_velocities
  State projected;                               // the scheme's state, v projected
  long steps = 0;
  double E0 = 0.0;
  double scale = 1.0;

  // The state state() reports: the scheme's, or with v projected.
  const State& reported() const { return projector ? projected : scheme->state(); }
  void update_projection() {
    if (!projector) return;
    projected = scheme->state();
    projected.v = projector->project(scheme->state());
  }

  void restart(const State& s) {
    scheme->initialize(s);
    update_projection();
    stepper = std::make_unique<IntervalStepper>(*scheme, options.dt, options.step_reduction);
    steps = 0;
    E0 = model.system.energy(s.q, s.v);
    scale = options.energy_scale > 0.0 ? options.energy_scale : (E0 != 0.0 ? std::abs(E0) : 1.0);
  }

  // Restarts from `s` made consistent (with `held` joint targets held while
  // it is projected), for set_state and set_joint_states.
  ConsistencyReport restart_consistent(const State& s, InconsistentPolicy policy,
                                       const std::vector<HeldRow>& held = {}) {
    InitialState init;
    init.state.t = s.t;
    init.state.q = s.q;
    init.state.v = s.v;
    const ConsistencyReport report = make_consistent(model.system, init, policy, 1e-13, held);
    restart(init.state);
    return report;
  }

  void start(const SimulationOptions& o) {
    if (!(std::isfinite(o.dt) && o.dt > 0.0))
      throw ModelError("SimulationOptions::dt must be a positive number of seconds");
    if (!(std::isfinite(o.energy_limit) && o.energy_limit >= 0.0))
      throw ModelError("SimulationOptions::energy_limit must be >= 0 (0: no limit)");
    options = o;
    scheme = make_scheme(model.system, o.scheme);
    if (o.project_velocities && model.system.constraint_count() > 0)
      projector = std::make_unique<VelocityProjector>(model.system);
    restart(model.initial.state);
  }

  const Body& body(const std::string& name) const {
    if (const Body* b = model.system.find_body(name)) return *b;
    throw ModelError("no body named '" + name + "' in model '" + model.name + "'");
  }
  // Joint `name` and its coordinates; a joint without any is refused, the
  // message starting with `caller`.
  std::pair<const Constraint*, const JointCoordinates*> joint_with_coordinates(
      const std::string& name, const std::string& caller) const {
    const Constraint& c = *model.system.constraints()[constraint_index(name)];
    const JointCoordinates* jc = joint_coordinates_of(c);
    if (!jc || jc->joint_coordinate_count() == 0)
      throw ModelError(caller + "joint '" + name + "' (" + std::string(c.type()) +
                       ") has no joint coordinates");
    return {&c, jc};
  }
  std::size_t constraint_index(const std::string& name) const {
    const auto& cs = model.system.constraints();
    for (std::size_t c = model.system.internal_constraint_count(); c < cs.size(); ++c)
      if (cs[c]->name() == name) return c;
    throw ModelError("no joint named '" + name + "' in model '" + model.name + "'");
  }
  // The step that produced State::lambda, for reactions: none (h = 0) when
  // the multipliers belong to the state (SUNDIALS) or before the first step.
  double reaction_step() const {
    require_multipliers(*scheme);
    return multipliers_of_step(*scheme) ? stepper->last_step() : 0.0;
  }
};

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Simulation::Simulation(System system, InitialState initial, SimulationOptions options,
                       InconsistentPolicy policy)
    : impl_(std::make_unique<Impl>()) {
  if (!system.finalized()) system.finalize();
  const int n = system.coordinate_count();
  if (initial.state.q.size() != n || initial.state.v.size() != n) {
    std::ostringstream s;
    s << "initial state has " << initial.state.q.size() << " coordinates and "
      << initial.state.v.size() << " rates; the system has " << n;
    throw ModelError(s.str());
  }
  impl_->model.name = "in-code model";
  impl_->model.source = "<code>";
  impl_->model.system = std::move(system);
  impl_->model.consistency = make_consistent(impl_->model.system, initial, policy);
  impl_->model.initial = std::move(initial);
  impl_->start(options);
}

Simulation::Simulation(Model model, std::optional<SimulationOptions> options)
    : impl_(std::make_unique<Impl>()) {
  const SimulationOptions o = options ? *options : options_of(model);
  impl_->model = std::move(model);
  impl_->start(o);
}

Simulation Simulation::load(const std::string& path, std::optional<SimulationOptions> options) {
  return Simulation(load_model(path), std::move(options));
}

SimulationOptions Simulation::options_of(const Model& model) {
  SimulationOptions o;
  o.scheme.name = model.simulation.scheme;
  o.scheme.newton = model.simulation.newton;
  o.scheme.cvode_method = model.simulation.cvode_method;
  o.scheme.ida_form = model.simulation.ida_form;
  o.scheme.rtol = model.simulation.rtol;
  o.scheme.atol = model.simulation.atol;
  o.scheme.order = model.simulation.order;
  o.scheme.adaptive = model.simulation.adaptive;
  o.scheme.formulation = model.simulation.formulation;
  o.dt = model.simulation.dt;
  o.energy_scale = model.simulation.energy_scale;
  o.step_reduction = model.simulation.step_reduction;
  return o;
}

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

const Model& Simulation::model() const { return impl_->model; }
const System& Simulation::system() const { return impl_->model.system; }
const Scheme& Simulation::scheme() const { return *impl_->scheme; }
const SimulationOptions& Simulation::options() const { return impl_->options; }

StepResult Simulation::step() { return step(impl_->options.dt); }

StepResult Simulation::step(double h) {
  if (!(std::isfinite(h) && h != 0.0))
    throw ModelError("Simulation::step(h): h must be a non-zero number of seconds");
  if (h < 0.0 && !multipliers_of_step(*impl_->scheme))
    throw ModelError(
        "Simulation::step(h): a backward step (h < 0) needs a Hamilton's-law "
        "scheme (endpoint, midpoint), not '" +
        std::string(impl_->scheme->name()) + "'");
  Impl& m = *impl_;
  const long k = m.steps + 1;
  const long reductions_before = m.stepper->tally().step_reductions;
  const std::optional<Failure> f = m.stepper->advance(h, k);
  m.update_projection();
  StepResult out;
  out.newton_iterations = m.stepper->last_newton_iterations();
  out.step_reductions = m.stepper->tally().step_reductions - reductions_before;
  if (f) {
    out.status = f->status;
    out.reason = f->reason;
    return out;
  }
  m.steps = k;
  if (m.options.energy_limit > 0.0) {
    const double dE = std::abs(energy_balance());
    if (!(dE <= m.options.energy_limit)) {
      out.status = StepStatus::Diverged;
      out.reason = describe_energy_divergence(dE, m.options.energy_limit, time(), k);
    }
  }
  return out;
}

RunResult Simulation::run(double t_end, Observer* observer) {
  Impl& m = *impl_;
  const double t0 = time();
  if (!(std::isfinite(t_end) && t_end > t0)) {
    std::ostringstream s;
    s << "Simulation::run(t_end): t_end = " << t_end << " s must be after the current time " << t0
      << " s";
    throw ModelError(s.str());
  }
  // A span shorter than dt is one short step; the count is checked as a run's.
  const double span = t_end - t0;
  long n = 1;
  try {
    if (span > m.options.dt) n = step_count(m.options.dt, span);
  } catch (const ModelError& e) {
    throw ModelError(std::string("Simulation::run(t_end): ") + e.what());
  }
  if (observer) {
    m.metrics = std::make_unique<MetricsAccumulator>(m.model.system, m.options.energy_scale);
    m.metrics->start(m.scheme->state(), m.scheme->energy_account());
    observer->on_start(m.model.system, state());
  }
  RunResult out;
  for (long i = 1; i <= n; ++i) {
    if (m.options.cancel && m.options.cancel->load(std::memory_order_relaxed)) {
      out.last = StepResult{};
      out.last.status = StepStatus::Interrupted;
      out.last.reason = describe_interruption(time(), m.steps + 1);
      break;
    }
    out.last = step(step_end_time(t0, m.options.dt, span, i, n) - time());
    if (!out.last.ok()) break;
    ++out.steps;
    // The metrics of the scheme's own state, as simulate() keeps them.
    if (observer)
      observer->on_step(state(), m.metrics->observe(m.scheme->state(), m.scheme->energy_account()),
                        *m.metrics);
  }
  return out;
}

double Simulation::time() const { return impl_->scheme->state().t; }
long Simulation::steps() const { return impl_->steps; }
const State& Simulation::state() const { return impl_->reported(); }

ConsistencyReport Simulation::set_state(const State& s, InconsistentPolicy policy) {
  const int n = system().coordinate_count();
  if (s.q.size() != n || s.v.size() != n) {
    std::ostringstream e;
    e << "set_state: the state has " << s.q.size() << " coordinates and " << s.v.size()
      << " rates; the system has " << n;
    throw ModelError(e.str());
  }
  if (!std::isfinite(s.t) || !s.q.allFinite() || !s.v.allFinite())
    throw ModelError("set_state: the state has a non-finite time, coordinate or rate");
  return impl_->restart_consistent(s, policy);
}

double Simulation::energy() const { return system().energy(state().q, state().v); }
double Simulation::initial_energy() const { return impl_->E0; }
double Simulation::energy_change() const { return (energy() - impl_->E0) / impl_->scale; }

EnergyAccount Simulation::work() const {
  const EnergyAccount* a = impl_->scheme->energy_account();
  return a ? *a : EnergyAccount{};
}

double Simulation::energy_balance() const {
  const State& s = impl_->scheme->state();
  const EnergyAccount w = work();
  return (system().energy(s.q, s.v) - impl_->E0 + w.dissipated - w.supplied) / impl_->scale;
}

Vector Simulation::position_residuals() const {
  Vector g(system().constraint_count());
  system().constraints(state().q, state().t, g);
  return g;
}

Vector Simulation::velocity_residuals() const {
  const int m = system().constraint_count();
  Matrix G(m, system().coordinate_count());
  Vector g_t(m);
  system().constraint_jacobian(state().q, state().t, G);
  system().constraint_time_derivative(state().q, state().t, g_t);
  return G * state().v + g_t;
}

BodyState Simulation::body_state(const std::string& name) const {
  const Body& b = impl_->body(name);
  const auto q = state().q.segment(b.offset(), b.coordinate_count());
  const auto v = state().v.segment(b.offset(), b.coordinate_count());
  BodyState out;
  if (const auto* rb = dynamic_cast<const RigidBody*>(&b)) {
    out.position = rb->origin_position(q);
    out.orientation = RigidBody::orientation(q);
    out.velocity = rb->origin_velocity(v);
    out.angular_velocity = RigidBody::angular_velocity(q, v);
    return out;
  }
  const Matrix B = b.point_map(b.centre_of_mass());
  out.position = B * q;
  out.velocity = B * v;
  return out;
}

void Simulation::set_body_state(State& s, const std::string& name, const BodyState& st) const {
  const Body& b = impl_->body(name);
  const int n = system().coordinate_count();
  if (s.q.size() != n || s.v.size() != n)
    throw ModelError("set_body_state: the state does not have the system's " + std::to_string(n) +
                     " coordinates; start from Simulation::state()");
  auto q = s.q.segment(b.offset(), b.coordinate_count());
  auto v = s.v.segment(b.offset(), b.coordinate_count());
  if (const auto* rb = dynamic_cast<const RigidBody*>(&b)) {
    const Pose X{st.position, st.orientation};
    q = rb->coordinates(X);
    v = rb->rates(X, st.velocity, st.angular_velocity);
    return;
  }
  if (dynamic_cast<const Particle*>(&b)) {
    q = st.position;
    v = st.velocity;
    return;
  }
  throw ModelError("set_body_state: body '" + name + "' is a " + std::string(b.type()) +
                   ", which has no world pose to set; edit State::q directly");
}

JointState Simulation::joint_state(const std::string& name) const {
  const auto [joint, jc] = impl_->joint_with_coordinates(name, "");
  JointState out;
  const int nj = jc->joint_coordinate_count();
  out.position.resize(nj);
  out.rate.resize(nj);
  for (int i = 0; i < nj; ++i) out.names.push_back(jc->joint_coordinate_name(i));
  joint_coordinates_at(*joint, *jc, state().q, state().v, out.position, out.rate);
  return out;
}

ConsistencyReport Simulation::set_joint_state(const std::string& name, const JointState& s) {
  return set_joint_states({{name, s}});
}

ConsistencyReport Simulation::set_joint_states(const std::map<std::string, JointState>& joints) {
  std::vector<HeldRow> held;
  for (const auto& [name, js] : joints) {
    const auto [joint, jc] = impl_->joint_with_coordinates(name, "set_joint_state: ");
    const Constraint& c = *joint;
    const int count = jc->joint_coordinate_count();
    for (const auto& [values, what] : {std::pair{&js.position, "positions"}, {&js.rate, "rates"}})
      if (values->size() != 0 && values->size() != count) {
        std::ostringstream e;
        e << "set_joint_state: joint '" << name << "' (" << c.type() << ") has " << count
          << " coordinate" << (count == 1 ? "" : "s") << "; got " << values->size() << " " << what;
        throw ModelError(e.str());
      }
    for (int i = 0; i < count; ++i) {
      JointTarget t{&c, i, std::nullopt, std::nullopt};
      if (js.position.size() != 0) t.position = js.position[i];
      if (js.rate.size() != 0) t.rate = js.rate[i];
      held.push_back(held_joint_target(t, time()));
    }
  }
  return impl_->restart_consistent(state(), InconsistentPolicy::Project, held);
}

std::vector<JointReaction> Simulation::reactions() const {
  const double h = impl_->reaction_step();
  return joint_reactions(system(), impl_->stepper->last_step_start(), state().q, state().t, h,
                         state().lambda);
}

JointReaction Simulation::reaction(const std::string& joint) const {
  const double h = impl_->reaction_step();
  return joint_reaction(system(), impl_->constraint_index(joint), impl_->stepper->last_step_start(),
                        state().q, state().t, h, state().lambda);
}

}  // namespace hamilton
