#include "hamilton/null_space.hpp"

#include <cmath>

#include "hamilton/rotation.hpp"

namespace hamilton {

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
