#pragma once
// Joint reaction forces from the step multipliers.
//
// A step of Hamilton's law applies the constraint force -Gd(q1, q2)^T lm to
// the coordinates (hamilton_scheme.hpp; State::lambda holds lm after each
// step). For one joint that generalized force, restricted to the
// coordinates of the body it acts on, is reduced to a force and a torque at
// a point (a wrench): with a few body points x_i (the centre of mass, and
// for a body with extent the points one metre along each body axis from it)
// the generalized force Q is written as point forces f_i with
// Q = sum_i B(xi_i)^T f_i, and
//
//   force = sum_i f_i,   torque = sum_i (x_i - p) x f_i,
//
// which gives the same virtual work as Q on every rigid motion of the body
// (for a director body the parts of Q that would strain the directors are
// carried by the directors' own rows and drop out of the torque).
//
// Which body, which point, which axes:
// - a frame joint (spherical, revolute, ..., distance) between bodies A and B
//   reports the wrench on B at the origin of its frame M, or, when B is the
//   world, on A at the origin of its frame F; components in the axes of F
//   (the joint frame; M's axes when F has none, the world's when neither);
// - any other joint (point_on_surface) reports the wrench on its last body
//   about that body's centre of mass, in world axes.
// The wrench is what the joint exerts ON that body: a pendulum hanging at
// rest from a hinge gets +m g upwards.
//
// Units: force in N, torque in N m, point in m (world), for bodies whose
// coordinates are positions in m (particles, director rigid bodies).

#include <string>
#include <vector>

#include "hamilton/scheme.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// The force and torque one joint transmits to one of its bodies.
struct JointReaction {
  std::string joint;     ///< the joint's name
  std::string body;      ///< the body the wrench acts on
  Vector3 point;         ///< m, world: where the force acts (the torque is about it)
  Matrix3 axes;          ///< columns: the reporting frame's axes in world
  Vector3 force;         ///< N, components in `axes`
  Vector3 torque;        ///< N m, about `point`, components in `axes`
  Vector3 force_world;   ///< N, world components
  Vector3 torque_world;  ///< N m, about `point`, world components
  /// |force| (N).
  double force_magnitude() const { return force_world.norm(); }
};

/// The wrench of constraint `c` from the multipliers `lambda` (the whole
/// system's rows, State::lambda) of the step from q1 to q2 ending at time t2
/// (s), step h (s). The constraint force is taken as in the step equations,
/// -Gd(q1, q2, t2 - h/2)^T lambda, and the body points at the step midpoint.
/// For a state that is not the end of a step (q1 == q2, h == 0) it is
/// -G(q, t)^T lambda at q. Throws ModelError for a constraint with no body.
JointReaction joint_reaction(const System& system, std::size_t c, const VectorView& q1,
                             const VectorView& q2, double t2, double h, const VectorView& lambda);

/// True when the scheme's State::lambda are the multipliers of the step
/// just taken (Hamilton's law: endpoint, midpoint), so that a reaction is
/// taken over the step; false when they belong to the state (cvode, ida).
bool multipliers_of_step(const Scheme& scheme);

/// Throws ModelError, naming the scheme, when it has no multipliers
/// (implicit eliminates the constraint).
void require_multipliers(const Scheme& scheme);

/// joint_reaction() for every constraint that is not a body's own (director)
/// rows, in System::constraints() order.
std::vector<JointReaction> joint_reactions(const System& system, const VectorView& q1,
                                           const VectorView& q2, double t2, double h,
                                           const VectorView& lambda);

}  // namespace hamilton
