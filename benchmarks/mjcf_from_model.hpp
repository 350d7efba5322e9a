#pragma once
// The MJCF (MuJoCo's model format) of a loaded libhamilton model, written
// from the Model itself so that the peer benchmark (mujoco_peer.cpp) runs
// the same masses, inertias, lengths, initial state and gravity in both
// engines. Each rigid body becomes an MJCF body placed at its initial pose
// (so MuJoCo's reference configuration qpos = 0 is libhamilton's initial
// state), the joints that span a tree from the world become hinges (revolute,
// in_plane_revolute), slides (prismatic) or welds (fixed: a body without a
// joint), with their joint dampers as MJCF joint damping and no limits, a
// hinge that closes a loop becomes a `connect` equality, MuJoCo's soft point
// constraint, and a coupler (URDF mimic) a soft `joint` equality. Anything
// else (particles, other joint types, effects other than gravity and joint
// dampers) is refused with a one-line reason naming the element.

#include <string>
#include <utility>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "model/model.hpp"

namespace hamilton::bench {

/// A joint closing a loop: the same point on two bodies (nullptr: the world).
struct LoopClosure {
  std::string joint;  ///< the libhamilton joint's name
  const Body* body_A = nullptr;
  const Body* body_B = nullptr;
  Vector3 p_A = Vector3::Zero();  ///< m, body A's frame
  Vector3 p_B = Vector3::Zero();  ///< m, body B's frame
};

struct MjcfOptions {
  std::string integrator = "RK4";  ///< RK4 | Euler
  /// solref of the loop-closing equalities: time constant (s), damping
  /// ratio. MuJoCo's default is (0.02, 1); it refuses time constants under
  /// two steps.
  double loop_time_constant = 0.02;
  double loop_damping_ratio = 1.0;
  /// solimp of every equality (its d0 = dmax; width 1 mm), the share of
  /// the constraint force MuJoCo applies; <= 0: MuJoCo's default (0.9 .. 0.95).
  double equality_impedance = 0.0;
};

struct MjcfScene {
  std::string xml;
  /// Files the xml includes (name, content): subtrees nested deeper than
  /// MuJoCo's XML parser accepts.
  std::vector<std::pair<std::string, std::string>> includes;
  /// Initial joint rates (rad/s) in MuJoCo's qvel order (the hinges in
  /// the order they are written).
  std::vector<double> qvel0;
  std::vector<LoopClosure> closures;
  /// How many couplers became `joint` equalities (soft, as the closures).
  std::size_t joint_equalities = 0;
};

/// Throws std::runtime_error naming the body, joint or effect it cannot
/// translate.
MjcfScene mjcf_from_model(const Model& model, const MjcfOptions& options = {});

/// The pose of a rigid body's frame in a libhamilton state (q global).
Pose body_pose(const Body& body, const VectorView& q);

}  // namespace hamilton::bench
