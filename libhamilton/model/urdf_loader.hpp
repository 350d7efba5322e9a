#pragma once
// URDF import (through urdfdom): a tree of links and joints becomes director
// rigid bodies and frame joints, started in the configuration the joint
// positions give.
//
// Mapping (the reasons are in urdf_loader.cpp):
// - link -> RigidBody named after the link: mass, centre of mass at the
//   <inertial> origin, the tensor rotated from the inertial frame into the
//   link frame (the body frame is the link frame).
// - revolute, continuous -> RevoluteJoint about the URDF axis; prismatic ->
//   PrismaticJoint along it; planar -> PlanarJoint normal to it (the axis is
//   given in the joint frame, which is the child link frame at the joint
//   origin); floating -> no joint, a free body.
// - fixed -> the child link is merged into its parent's body (combined mass,
//   centre of mass and inertia) when merge_fixed_joints, otherwise a
//   FixedJoint. Links without mass are always merged into their parent; a
//   massless link on a moving joint is an error.
// - the root link is welded to the world (FixedJoint); a root without mass
//   (a "world" or "base" frame) IS the world, and its children attach to it.
// - mimic -> JointCoupler (follower = multiplier leader + offset, the
//   follower started there unless given); <dynamics damping> -> JointDamper
//   (options.joint_damping); <limit lower upper> -> JointLimit
//   (options.joint_limits, on by default). Friction (Coulomb) is not
//   modelled, nor limits that cannot be (a revolute range of a turn or
//   more) or are switched off: one log line per model says which joints
//   carry them. <visual>s become
//   the bodies' geometry (urdf_visuals.hpp); collision geometry is ignored;
//   meshes need not exist (a missing one is drawn as a box).
//
// Every problem is a ModelFileError "FILE:LINE:COLUMN: link 'x': reason"
// (or "joint 'x'"), one line; urdfdom's own messages are passed through
// with the file name and never reach the terminal by themselves.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "hamilton/types.hpp"
#include "model.hpp"

namespace hamilton {

struct UrdfOptions {
  /// URDF says nothing about gravity: on by default, on every body.
  bool gravity = true;
  Vector3 g = Vector3(0.0, 0.0, -9.81);  ///< m/s^2, world
  bool merge_fixed_joints = true;
  /// <dynamics damping> as joint dampers; false: the file's damping is ignored
  /// (said once, as a notice).
  bool joint_damping = true;
  /// <limit lower upper> of revolute and prismatic joints as joint limits
  /// (unilateral stops, restitution 0; docs/urdf.md says which schemes hold
  /// them); false: ignored (said once, as a notice).
  bool joint_limits = true;
  /// Initial positions (rad or m) and rates (rad/s or m/s) of one-degree-of-
  /// freedom joints (revolute, continuous, prismatic) by URDF joint name;
  /// every other joint starts at 0, the URDF reference pose.
  std::map<std::string, double> joint_positions;
  std::map<std::string, double> joint_velocities;
};

/// Model::simulation holds the defaults, except energy_scale: with gravity it
/// is sum_b m_b |g| L, L the largest distance of a body's centre of mass from
/// the root link's origin at the start (0, meaning |E0|, without gravity).
Model load_urdf_model(const std::string& path, const UrdfOptions& options = {});
/// `display_name` stands for the file in messages and in Model::source.
Model load_urdf_model_from_string(const std::string& xml, const std::string& display_name,
                                  const UrdfOptions& options = {});

// ---- The pieces of a URDF import, for models that add to a robot (the
// YAML `include:`, yaml_loader.cpp).

/// A robot added to a System that is still being built.
struct UrdfRobot {
  std::string name;  ///< the <robot name>
  Vector q0, v0;     ///< initial coordinates and rates of the robot's bodies, in order
  Vector3 root_origin = Vector3::Zero();  ///< the root link's origin, world: the reach's reference
  /// Links that are not bodies of their own -> the body that carries them
  /// ("world" for the massless root and what is welded to it).
  std::map<std::string, std::string> merged_links;
  std::vector<std::string> names;  ///< the body, joint and effect names the robot took
  ModelGeometry geometry;          ///< the links' <visual>s, by the body carrying them
};

/// Reports a bad entry of UrdfOptions::joint_positions or joint_velocities
/// ("joint_positions", joint, reason) where it was written; it must throw.
using UrdfOptionError = std::function<void(const std::string& option, const std::string& joint,
                                           const std::string& reason)>;

/// Adds the robot's bodies, joints and (with options.gravity) gravity to
/// `system`, which is not finalized, after what it already holds.
UrdfRobot add_urdf_robot(System& system, const std::string& xml, const std::string& file,
                         const UrdfOptions& options, const UrdfOptionError& option_error = {});

/// sum_b m_b |g| L, L the largest distance of a body's centre of mass from
/// `origin` in state `s`: the potential-energy scale of a robot under gravity
/// (|E0| would depend on where the world origin is). `system` is finalized.
double gravity_energy_scale(const System& system, const State& s, const Vector3& g,
                            const Vector3& origin);

}  // namespace hamilton
