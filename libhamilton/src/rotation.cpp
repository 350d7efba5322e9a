#include "hamilton/rotation.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

Matrix3 rotation_from_rpy(double roll, double pitch, double yaw) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(yaw, Vector3::UnitZ()) * AngleAxisd(pitch, Vector3::UnitY()) *
          AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

Matrix3 rotation_from_axis_angle(const Vector3& axis, double angle) {
  const double n = axis.norm();
  if (!(std::isfinite(n) && n > 0.0)) throw ModelError("a rotation axis must be a nonzero vector");
  if (!std::isfinite(angle)) throw ModelError("a rotation angle must be finite");
  return Eigen::AngleAxisd(angle, axis / n).toRotationMatrix();
}

Matrix3 frame_around_axis(const Vector3& axis) {
  const double n = axis.norm();
  if (!(std::isfinite(n) && n > 0.0)) throw ModelError("a joint axis must be a nonzero vector");
  const Vector3 z = axis / n;
  Index k = 0;
  z.cwiseAbs().minCoeff(&k);  // first least-aligned coordinate axis
  Vector3 x = Vector3::Unit(k) - z[k] * z;
  x.normalize();
  Matrix3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

bool is_rotation(const Matrix3& R, double tolerance) {
  if (!R.allFinite()) return false;
  return (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff() <= tolerance &&
         R.determinant() > 0.0;
}

Matrix3 nearest_rotation(const Matrix3& M) {
  const Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0.0) {
    Matrix3 U = svd.matrixU();
    U.col(2) = -U.col(2);
    R = U * svd.matrixV().transpose();
  }
  return R;
}

Vector3 rotation_vector(const Matrix3& R) {
  // Through the quaternion: robust at small angles and near pi.
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(R).normalized());
  return aa.angle() * aa.axis();
}

Matrix3 cross_matrix(const Vector3& a) {
  Matrix3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Matrix3 rotation_vector_rate_map(const Vector3& theta) {
  const double a = theta.norm();
  const Matrix3 S = cross_matrix(theta);
  // Coefficient of [theta]x^2; its series 1/12 + a^2/720 near zero avoids 0/0.
  const double c = a < 1e-4 ? 1.0 / 12.0 + a * a / 720.0
                            : 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  return Matrix3::Identity() - 0.5 * S + c * S * S;
}

}  // namespace hamilton
