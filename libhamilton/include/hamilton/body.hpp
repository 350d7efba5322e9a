#pragma once
// A body owns generalized coordinates and a constant mass-matrix block.
//
// Every body type in libhamilton has a position map that is LINEAR in its
// coordinates: the world position of a body-fixed point xi is
//   x(xi) = B(xi) q_body,
// and a body-fixed direction n maps to e(n) = D(n) q_body. A particle has
// B = I; a director rigid body has B = [I, xi_1 I, xi_2 I, xi_3 I]. Joints and
// effects are written on these maps ("markers"), so they never look inside a
// body, and linear maps keep quadratic joints quadratic (docs/theory.md, directors).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class Constraint;

/// A body: its coordinates, its constant mass block and its linear point map.
class Body {
 public:
  /// `name`: the model's name of the body (used in every message).
  explicit Body(std::string name) : name_(std::move(name)) {}
  virtual ~Body() = default;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  /// The model's name of the body.
  const std::string& name() const { return name_; }
  /// The YAML type name ("rigid_body", "particle", ...).
  virtual std::string_view type() const = 0;

  /// Number of generalized coordinates (3 for a particle, 12 for a director rigid body).
  virtual int coordinate_count() const = 0;
  /// Short label of coordinate i, used in CSV headers and failure reports ("x", "d1_y").
  virtual std::string coordinate_name(int i) const = 0;
  /// Constant, symmetric positive (semi)definite block of the mass matrix
  /// (kg for position coordinates, kg m^2 for directors).
  virtual const Matrix& mass_matrix() const = 0;
  /// Total mass (kg); the centre of mass is at point_map(centre_of_mass()).
  virtual double mass() const = 0;
  /// Body-frame position of the centre of mass (m).
  virtual Vector3 centre_of_mass() const { return Vector3::Zero(); }

  /// x(xi) = point_map(xi) * q_body (m): 3 x coordinate_count; xi_B in m, body frame.
  virtual Matrix point_map(const Vector3& xi_B) const = 0;
  /// e(n) = direction_map(n) * q_body: a body-fixed direction n in world, 3 x
  /// coordinate_count. For a linear point map it is the difference of two
  /// point maps (exact); bodies may give it directly.
  virtual Matrix direction_map(const Vector3& n_B) const {
    return point_map(n_B) - point_map(Vector3::Zero());
  }
  /// True when the body can carry points other than its reference point.
  virtual bool has_extent() const { return false; }

  /// Rows a body imposes on its own coordinates (directors stay orthonormal).
  virtual std::vector<std::unique_ptr<Constraint>> internal_constraints() const;

  /// First global coordinate index of this body; assigned by System::finalize().
  int offset() const { return offset_; }
  /// Sets offset(); System::finalize() does this.
  void set_offset(int offset) { offset_ = offset; }

 private:
  std::string name_;
  int offset_ = -1;
};

}  // namespace hamilton
