#pragma once
// The joint coordinates of a joint, for output and tests: a revolute
// joint's angle, a prismatic joint's displacement, ... computed from the
// joint's local coordinates q and rates v (in Constraint::dofs() order).
//
// The rate is the exact time derivative of the reported coordinate along
// dq/dt = v (on the constraint manifold it is the relative angular or linear
// velocity along the joint axis). Angles are in (-pi, pi]: unwrapping a
// time series is the output's job.

#include <string>

#include "hamilton/constraint.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

class JointCoordinates {
 public:
  virtual ~JointCoordinates() = default;
  /// Fixed and distance joints report none.
  virtual int joint_coordinate_count() const = 0;
  /// Short label, e.g. "angle", "displacement" (output column JOINT.label).
  virtual std::string joint_coordinate_name(int i) const = 0;
  /// position and rate have joint_coordinate_count() entries.
  virtual void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                 VectorOut rate) const = 0;
};

/// The joint-coordinate interface of a constraint, or nullptr when it has none.
inline const JointCoordinates* joint_coordinates_of(const Constraint& c) {
  return dynamic_cast<const JointCoordinates*>(&c);
}

/// The coordinates and rates of `joint` (whose interface is `jc`) at the
/// system's global q and v: the joint's entries gathered, then evaluated.
inline void joint_coordinates_at(const Constraint& joint, const JointCoordinates& jc,
                                 const VectorView& q, const VectorView& v, VectorOut position,
                                 VectorOut rate) {
  Vector local_q(joint.local_size()), local_v(joint.local_size());
  gather(joint, q, local_q);
  gather(joint, v, local_v);
  jc.joint_coordinates(local_q, local_v, position, rate);
}

}  // namespace hamilton
