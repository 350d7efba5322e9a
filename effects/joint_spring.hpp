#pragma once
// A linear spring on a joint coordinate (a torsional spring on a revolute
// joint's angle, an axial spring on a prismatic joint's displacement):
//
//   V = k/2 delta^2,   delta = theta - theta0,
//
// stiffness k >= 0 (N m/rad or N/m), rest position theta0 (rad or m).
// For an angle, delta is wrapped into (-pi, pi]: the joint's configuration
// is a circle and the state holds no winding count, so the spring is linear
// for |delta| < pi and periodic beyond (V is continuous, with a cusp at
// delta = +-pi where the torque changes sign).
//
// V is not quadratic in the director coordinates. Its discrete gradient is
// the secant slope in delta times the coordinate's discrete gradient
// (scalar_joint_coordinate.hpp), Gd . dq = dtheta (the unwrapped increment):
//
//   dV(q1, q2) = s Gd(q1, q2),   s = (V2 - V1) / dtheta = k/2 (delta1 + delta2) (delta2 - delta1) /
//   dtheta,
//
// where (delta2 - delta1) / dtheta is 1 unless the step crosses the cusp.
// So dV . dq = V2 - V1 exactly (E2 - E1 = W_nc per step), and the spring is
// internal to the joint's two bodies: momenta are kept.

#include "hamilton/potential.hpp"
#include "joints/scalar_joint_coordinate.hpp"

namespace hamilton {

class JointSpring final : public Potential {
 public:
  /// Acts on coordinate `coordinate` of `joint` (see ScalarJointCoordinate),
  /// between the joint's bodies. Throws ModelError naming this effect for a
  /// joint without such a coordinate or a stiffness or rest position that is
  /// not finite (stiffness also >= 0).
  JointSpring(std::string name, const Constraint& joint, double stiffness, double rest_position,
              int coordinate = 0);

  std::string_view type() const override { return "joint_spring"; }
  double stiffness() const { return k_; }
  double rest_position() const { return theta0_; }
  /// delta(q), wrapped for an angle.
  double deflection(const VectorView& q) const;

  double energy(const VectorView& q) const override;
  void gradient(const VectorView& q, VectorOut dV) const override;
  void hessian(const VectorView& q, MatrixOut H) const override;
  bool is_quadratic() const override { return false; }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, VectorOut dV) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                    MatrixOut H) const override;

 private:
  /// s, and ds/dq2 = slope_derivative grad theta(q2).
  double secant_slope(const VectorView& q1, const VectorView& q2, double& slope_derivative) const;
  ScalarJointCoordinate theta_;
  double k_, theta0_;
};

}  // namespace hamilton
