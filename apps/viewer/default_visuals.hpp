#pragma once
// What the player draws where a model gave no geometry (docs/cli.md,
// "The 3-D player"):
// - a particle: a sphere;
// - a rod-like rigid body (its inertia-equivalent box is more than 2.5
//   times longer than wide): a capsule along its longest principal axis,
//   spanning its joint points (the frames joints put on it) and its centre
//   of mass; any other rigid body: its inertia-equivalent box (the uniform
//   box of the same mass and principal moments), in its principal axes;
// - a mesh that could not be found or read: the box around the body's joint
//   points and centre of mass, 0.06 scene scales thick (the inertia box of a
//   rigid body without joints), see-through;
// - a frame joint: a small triad (x red, y green, z blue) at its frame on
//   the moving body (B, or A when B is the world).
// Sizes of spheres, rod radii and triads scale with the scene (scene_scale).

#include <string>
#include <vector>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"
#include "model/geometry.hpp"

namespace hamilton::viewer {

// m: the size of the scene at the start (the extent of the bodies' origins,
// centres of mass and joint points, and of the bodies' own sizes).
double scene_scale(const System& system, const State& s0);

// The palette colour of the i-th body.
Colour body_colour(std::size_t i);

// The default visuals of `body` (see above).
std::vector<Visual> default_visuals(const Body& body, const System& system, double scale);

// The box drawn for a mesh that could not be found or read (see above).
Visual placeholder_box(const Body& body, const System& system, const Visual& mesh, double scale);

struct JointMarker {
  std::string name;
  int body = -1;  ///< the index of the body it sits on; -1: the world
  Vector3 p = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
};

// One triad per frame joint.
std::vector<JointMarker> joint_markers(const System& system);

}  // namespace hamilton::viewer
