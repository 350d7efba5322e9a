#pragma once
// The paper's bowl built in code (independent of the YAML loader):
// m = 1 kg, z = a x^2 + b y^2, g = 9.806555 m/s^2, x0 = 1, y0 = 0,
// u0 = 0, v0 = 0.2, z0 and w0 from the constraint.

#include <memory>

#include "bodies/particle.hpp"
#include "effects/gravity.hpp"
#include "effects/viscous_drag.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/system.hpp"
#include "joints/point_on_surface.hpp"

namespace hamilton::testing {

inline constexpr double kPaperGravity = 9.806555;

struct Bowl {
  System system;
  State initial;
};

inline Bowl make_bowl(double a = 0.5, double b = 0.5, double drag = 0.0) {
  Bowl bowl;
  auto& p = bowl.system.emplace_body<Particle>("particle", 1.0);
  bowl.system.add_constraint(std::make_unique<PointOnSurface>("bowl", p, Vector3::Zero(),
                                                              std::make_shared<Paraboloid>(a, b)));
  bowl.system.add_potential(std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p},
                                                      Vector3(0, 0, -kPaperGravity)));
  if (drag > 0.0)
    bowl.system.add_force(std::make_unique<ViscousDrag>("drag", p, Vector3::Zero(), drag));
  bowl.system.finalize();
  InitialState init;
  init.state.q = Vector3(1, 0, 0);
  init.state.v = Vector3(0, 0.2, 0);
  init.position_free = {false, false, true};
  init.velocity_free = {false, false, true};
  make_consistent(bowl.system, init, InconsistentPolicy::Refuse);
  bowl.initial = init.state;
  return bowl;
}

}  // namespace hamilton::testing
