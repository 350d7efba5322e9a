#include "check_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "run_setup.hpp"
#include "schemes/scheme_factory.hpp"

namespace msim {

namespace {

// The largest |g(q0)| (m) and |G v0 + g_t| (m/s) at the model's initial state.
struct Residuals {
  double position = 0.0, velocity = 0.0;
};

Residuals initial_residuals(const hamilton::System& sys, const hamilton::State& s) {
  Residuals r;
  const int m = sys.constraint_count();
  if (m == 0) return r;
  hamilton::Vector g(m);
  sys.constraints(s.q, s.t, g);
  r.position = g.cwiseAbs().maxCoeff();
  // G v + g_t on the sparse path the run's metrics use: a dense G of a
  // 10,000-link chain would not fit in memory.
  hamilton::VelocityProjector projector(sys);
  projector.project(s);
  r.velocity = projector.velocity_residual().cwiseAbs().maxCoeff();
  return r;
}

// The model's scheme, built and taken through its first step: a model that
// cannot be simulated is found here, not by `run`.
bool first_step_works(const hamilton::Model& model) {
  const hamilton::SchemeSpec spec = scheme_spec(model, {});
  const std::unique_ptr<hamilton::Scheme> scheme = hamilton::make_scheme(model.system, spec);
  hamilton::RunOptions o = run_options(model, {});
  o.duration = o.dt;
  const hamilton::RunSummary r = hamilton::simulate(model.system, *scheme, model.initial.state, o);
  if (r.completed && !r.failure) {
    std::printf("first step   %s, dt %g s: done\n", spec.name.c_str(), o.dt);
    return true;
  }
  std::printf("first step   %s, dt %g s: FAILED: %s\n", spec.name.c_str(), o.dt,
              r.failure ? r.failure->reason.c_str() : "no reason given");
  return false;
}

}  // namespace

int check_command(const std::string& model_path) {
  const hamilton::Model model = hamilton::load_model(model_path);
  const hamilton::System& sys = model.system;
  std::printf("model        %s%s%s\n", model_path.c_str(), model.name.empty() ? "" : " ",
              model.name.empty() ? "" : ("(" + model.name + ")").c_str());
  std::printf("bodies       %zu\n", sys.bodies().size());
  for (const auto& b : sys.bodies())
    std::printf("  %-20s %-12s %2d coordinates, mass %g kg\n", b->name().c_str(),
                std::string(b->type()).c_str(), b->coordinate_count(), b->mass());
  std::printf("joints       %zu\n", sys.constraints().size());
  for (std::size_t c = 0; c < sys.constraints().size(); ++c) {
    const auto& j = *sys.constraints()[c];
    std::printf("  %-20s %-18s %d row(s)\n", j.name().c_str(), std::string(j.type()).c_str(),
                j.rows());
  }
  std::printf("effects      %zu\n", sys.potentials().size() + sys.forces().size());
  bool gravity = false;
  for (const auto& p : sys.potentials()) gravity = gravity || p->type() == "gravity";
  for (const auto& p : sys.potentials())
    std::printf("  %-20s %s (potential)\n", p->name().c_str(), std::string(p->type()).c_str());
  for (const auto& f : sys.forces())
    std::printf("  %-20s %s (force)\n", f->name().c_str(), std::string(f->type()).c_str());
  std::printf("gravity      %s\n", gravity ? "on" : "off (no gravity effect)");
  const hamilton::RedundancyReport red = hamilton::find_redundant_rows(sys, model.initial.state);
  const int independent = sys.constraint_count() - static_cast<int>(red.dependent_rows.size());
  std::printf("coordinates  %d\nconstraints  %d rows\ndegrees of freedom %d\n",
              sys.coordinate_count(), sys.constraint_count(), sys.coordinate_count() - independent);
  if (!red.checked)
    std::printf("redundant constraints: none possible (%s)\n", red.note.c_str());
  else if (red.dependent_rows.empty())
    std::printf("redundant constraints: none (rank %d)\n", red.rank);
  else {
    std::printf("redundant constraints: %zu row(s), dropped by the endpoint/midpoint schemes:\n",
                red.dependent_rows.size());
    for (const auto& o : red.dependent)
      std::printf("  %-20s %s\n", o.component.c_str(), o.equation.c_str());
  }
  const auto& c = model.consistency;
  const Residuals res = initial_residuals(sys, model.initial.state);
  if (c.moved_given_values())
    std::printf(
        "initial conditions projected onto the constraints: positions moved %.3e m, "
        "velocities %.3e m/s\n",
        c.position_moved, c.velocity_moved);
  else
    std::printf(
        "initial conditions consistent as given (free entries solved from the constraints)\n");
  std::printf("  at t = 0: max |g| = %.3e, max |G v + g_t| = %.3e\n", res.position, res.velocity);
  if (!first_step_works(model)) return kSimulationFailed;
  return kSuccess;
}

}  // namespace msim
