#pragma once
// Joint coordinates and rates given as initial conditions (a model's
// `initial: joint_positions:`, Simulation::set_joint_state): each target is
// held while the state is made consistent (make_consistent, HeldRow) by the
// prescribed-motion row (prescribed_motion.hpp) of a motion through it,
//
//   f(t) = position + rate (t - t0),
//
// so the position projection holds theta(q) = position (wrapped into
// (-pi, pi] for an angle, so targets near +-pi are fine) and the velocity
// projection holds the coordinate's rate at `rate` (its g_t is -f'(t0)).

#include <optional>
#include <vector>

#include "hamilton/initial_conditions.hpp"

namespace hamilton {

struct JointTarget {
  const Constraint* joint = nullptr;
  int coordinate = 0;              ///< JointCoordinates index
  std::optional<double> position;  ///< rad or m; none: not held in positions
  std::optional<double> rate;      ///< rad/s or m/s; none: not held in velocities
};

/// The held row of `target` at time t0 (s), on a finalized system's joint.
/// Throws ModelError naming the joint when it has no such coordinate or a
/// value is not finite.
HeldRow held_joint_target(const JointTarget& target, double t0);

}  // namespace hamilton
