#pragma once
// A point mass: three Cartesian coordinates, mass matrix m I.

#include "hamilton/body.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

class Particle final : public Body, public MovableBody {
 public:
  /// Throws ModelError unless mass is finite and positive.
  Particle(std::string name, double mass);

  std::string_view type() const override { return "particle"; }
  int coordinate_count() const override { return 3; }
  std::string coordinate_name(int i) const override;
  const Matrix& mass_matrix() const override { return mass_matrix_; }
  double mass() const override { return mass_; }
  Matrix point_map(const Vector3& xi_B) const override;
  /// The reduced step's piece (null_space.hpp): a point has no rows of its
  /// own; its twist is its velocity, T = I.
  int twist_count() const override { return 3; }
  void null_space_block(const VectorView&, MatrixOut T) const override { T.setIdentity(); }
  void increment_start(const VectorView&, MotionStart&) const override {}
  void increment_from(const MotionStart&, const Matrix3&, const Vector3& dx,
                      VectorOut dq) const override {
    dq = dx;
  }

 private:
  double mass_;
  Matrix mass_matrix_;
};

}  // namespace hamilton
