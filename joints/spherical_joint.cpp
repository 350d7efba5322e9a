#include "spherical_joint.hpp"

#include "frame_yaml.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

SphericalJoint::SphericalJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                               const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "spherical", body_A, X_AF, body_B, X_BM, false),
      FrameTreeJoint(frame_A(), frame_B()) {
  add_point_rows();
}

int SphericalJoint::joint_coordinate_count() const {
  return frame_A().has_axes() && frame_B().has_axes() ? 3 : 0;
}

std::string SphericalJoint::joint_coordinate_name(int i) const {
  static const char* names[] = {"rx", "ry", "rz"};
  return names[i];
}

void SphericalJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                       VectorOut rate) const {
  if (joint_coordinate_count() == 0) return;
  const FrameState A = state_A(q, v), B = state_B(q, v);
  // R_AB(i, j) = e_i(A) . e_j(B) and its rate.
  Matrix3 R, R_dot;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R(i, j) = A.e[i].dot(B.e[j]);
      R_dot(i, j) = A.e_dot[i].dot(B.e[j]) + A.e[i].dot(B.e_dot[j]);
    }
  // dR_AB/dt = [w]x R_AB with w the relative angular velocity in A: the skew
  // part of dR R^T (exactly skew on the rotation manifold).
  const Matrix3 W = R_dot * R.transpose();
  const Vector3 w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
  const Vector3 theta = rotation_vector(R);
  position = theta;
  rate = rotation_vector_rate_map(theta) * w;
}

void SphericalJoint::relative_twist(const VectorView&, MatrixOut S, MatrixOut U_w,
                                    MatrixOut U_nu) const {
  S.setIdentity();
  U_w.setZero();
  U_nu.setZero();
}

// The start: -s.
void SphericalJoint::motion_start(const VectorView& q, MotionStart& start) const {
  start.head<3>() = -separation_at(q);
}

void SphericalJoint::relative_motion_from(const MotionStart& start, const Matrix3&,
                                          const VectorView& nu, Matrix3& dR_rel,
                                          Vector3& ds) const {
  dR_rel = rotation_exp_increment(nu.head<3>());
  ds = start.head<3>();
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, spherical) {
  using namespace hamilton;
  return frame_joint_type<SphericalJoint>(
      "spherical",
      "a ball joint: frame origins coincide (3 rows); coordinates the rotation vector of M in F",
      {true, true, 3, false, true}, false);
}
