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
  return std::sin(angle) * K + (2.0 * std::sin(0.5 * angle) * std::sin(0.5 * angle)) * (K * K);
}

Matrix3 rotation_exp_increment(const Vector3& theta) {
  const double a = theta.norm();
  if (a == 0.0) return Matrix3::Zero();
  return rotation_increment_about(theta / a, a);
}

}  // namespace hamilton
