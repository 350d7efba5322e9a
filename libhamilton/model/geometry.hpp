#pragma once
// What the bodies of a model look like: shapes in each body's frame, for
// drawing only (no mass, no contact). A model file's `visual:` lists and a
// URDF's <visual> elements fill it; bodies without an entry are drawn with
// defaults by the player (apps/viewer/default_visuals.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

/// Linear RGB in [0, 1] and opacity.
struct Colour {
  double r = 0.6, g = 0.6, b = 0.65, a = 1.0;
};

struct Visual {
  enum class Shape { Box, Sphere, Cylinder, Capsule, Mesh };
  Shape shape = Shape::Box;
  /// Box: the full edge lengths along the visual's x, y, z (m). Sphere:
  /// the radius in x. Cylinder and capsule: the radius in x and, in y, the
  /// length along the visual's z (a capsule's between its caps' centres).
  /// Mesh: the scale per axis (the file's units times it are m).
  Vector3 size = Vector3::Ones();
  Vector3 p_BV = Vector3::Zero();      ///< the visual frame's origin in the body frame, m
  Matrix3 R_BV = Matrix3::Identity();  ///< its axes in the body frame
  std::optional<Colour> colour;        ///< unset: the body's default colour
  /// Mesh: the name the model gave, and the file it resolved to (empty
  /// when it could not be found: the player then draws a box of the body's
  /// size, and says so once).
  std::string mesh_name, mesh_file;
  std::string origin;  ///< where it was declared ("model.yaml:12", "robot.urdf link 'x'")
};

/// Visuals by body name; "world" holds those fixed in the world.
struct ModelGeometry {
  std::map<std::string, std::vector<Visual>> visuals;
};

}  // namespace hamilton
