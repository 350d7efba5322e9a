#include "hamilton/null_space.hpp"

#include <cmath>
#include <stdexcept>

#include "hamilton/rotation.hpp"

namespace hamilton {

void TreeJoint::discrete_relative_twist(const VectorView&, const VectorView&, MatrixOut, MatrixOut,
                                        MatrixOut) const {
  throw std::logic_error("TreeJoint::discrete_relative_twist(): the joint's rows are quadratic");
}

Matrix3 rotation_increment_about(const Vector3& unit_axis, double angle) {
  const Matrix3 K = cross_matrix(unit_axis);
  return rotation_increment_about(unit_axis, K * K, angle);
}

Matrix3 rotation_increment_about(const Vector3& unit_axis, const Matrix3& axis_squared,
                                 double angle) {
  const double half = std::sin(0.5 * angle);
  return std::sin(angle) * cross_matrix(unit_axis) + (2.0 * half * half) * axis_squared;
}

Matrix3 rotation_exp_increment(const Vector3& theta) {
  const double a = theta.norm();
  if (a == 0.0) return Matrix3::Zero();
  return rotation_increment_about(theta / a, a);
}

}  // namespace hamilton
