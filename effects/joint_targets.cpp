#include "joint_targets.hpp"

#include <cmath>
#include <sstream>

#include "effects/prescribed_motion.hpp"
#include "hamilton/errors.hpp"
#include "joints/joint_coordinates.hpp"

namespace hamilton {

HeldRow held_joint_target(const JointTarget& target, double t0) {
  const Constraint& joint = *target.joint;
  // Checks the coordinate first, so the error is the joint's own.
  const bool angle = ScalarJointCoordinate(joint, target.coordinate).is_angle();
  const std::string label = "joint '" + joint.name() + "': " +
                            joint_coordinates_of(joint)->joint_coordinate_name(target.coordinate);
  const double p = target.position.value_or(0.0), r = target.rate.value_or(0.0);
  if (!std::isfinite(p) || !std::isfinite(r))
    throw ModelError(label + ": the target must be a finite number");
  TimeFunction f = TimeFunction::Constant{p};
  if (r != 0.0) f = TimeFunction::Table{{t0 - 1.0, t0 + 1.0}, {p - r, p + r}};
  auto row = std::make_shared<PrescribedMotion>(joint.name(), joint, f, target.coordinate);
  row->assign_dofs();
  HeldRow out;
  out.constraint = std::move(row);
  out.in_positions = target.position.has_value();
  out.in_velocities = target.rate.has_value();
  std::ostringstream pos, vel;
  pos << label << " " << p << (angle ? " rad" : " m");
  vel << label << " rate " << r << (angle ? " rad/s" : " m/s");
  out.position_target = pos.str();
  out.velocity_target = vel.str();
  return out;
}

}  // namespace hamilton
