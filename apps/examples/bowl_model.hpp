#pragma once
// The paper's bowl built in code with the public API, shared by the
// examples: a 1 kg particle on z = a (x^2 + y^2) under gravity, started at
// x0 = 1 m, y0 = 0, u0 = 0, v0 = 0.2 m/s, with z0 and w0 left free for the
// constraints to fix (the same case as models/bowl.yaml for a = 0.5).

#include <cmath>
#include <memory>

#include "bodies/particle.hpp"
#include "effects/gravity.hpp"
#include "hamilton/simulation.hpp"
#include "joints/point_on_surface.hpp"
#include "joints/surface.hpp"

namespace examples {

inline constexpr double kGravity = 9.806555;  // m/s^2, the paper's value

inline hamilton::Simulation make_bowl_simulation(double a, double dt) {
  using namespace hamilton;
  System system;
  auto& particle = system.emplace_body<Particle>("particle", 1.0);  // kg
  system.add_constraint(std::make_unique<PointOnSurface>("bowl", particle, Vector3::Zero(),
                                                         std::make_shared<Paraboloid>(a, a)));
  system.add_potential(std::make_unique<Gravity>("gravity", std::vector<const Body*>{&particle},
                                                 Vector3(0, 0, -kGravity)));

  InitialState init;
  init.state.q = Vector3(1.0, 0.0, 0.0);      // m; z is solved for
  init.state.v = Vector3(0.0, 0.2, 0.0);      // m/s; w is solved for
  init.position_free = {false, false, true};  // z0 from the constraint
  init.velocity_free = {false, false, true};  // w0 from its derivative

  SimulationOptions options;
  options.scheme.name = "endpoint";
  options.dt = dt;
  return Simulation(std::move(system), std::move(init), options);
}

// Paper Eq. 8: the normal force (N) on the particle at position x (m) and
// velocity v (m/s), |lambda| |grad g1| for g1 = z - a (x^2 + y^2).
inline double normal_force(double a, const hamilton::Vector3& x, const hamilton::Vector3& v) {
  const double r2 = x.x() * x.x() + x.y() * x.y();
  const double u2 = v.x() * v.x() + v.y() * v.y();
  return (kGravity + 2.0 * a * u2) / std::sqrt(1.0 + 4.0 * a * a * r2);
}

}  // namespace examples
