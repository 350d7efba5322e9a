#pragma once
// A linear damper on a joint coordinate (viscous joint friction): a
// generalized force -c dtheta/dt along the coordinate,
//
//   Q(q, v) = -c (grad theta . v) grad theta,
//
// c >= 0 in N m s/rad (angle) or N s/m (displacement). The end-point scheme
// evaluates it at (qm, vm) with dq = h vm, so its discrete work over a step
// is dq . Q = -c h (grad theta(qm) . vm)^2 <= 0, and the energy balance
// E2 - E1 = dq . Q holds to round-off: the damper only removes energy, and
// exactly what it works.

#include "hamilton/force.hpp"
#include "joints/scalar_joint_coordinate.hpp"

namespace hamilton {

class JointDamper final : public Force {
 public:
  /// Throws ModelError naming this effect for a joint without such a
  /// coordinate, or damping that is not finite and >= 0.
  JointDamper(std::string name, const Constraint& joint, double damping, int coordinate = 0);

  std::string_view type() const override { return "joint_damper"; }
  double damping() const { return c_; }
  /// The joint whose coordinate it damps, and which coordinate.
  const Constraint& joint() const { return *joint_; }
  int coordinate() const { return coordinate_; }

  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;
  /// From the coordinate's gradient and its Hessian's bilinear maps: no
  /// local_size()-square matrices.
  bool has_jacobians_times() const override { return true; }
  void add_jacobians_times(const VectorView& q, const VectorView& v, double t, double a, double b,
                           const MatrixView& X, MatrixOut Y) const override;
  void evaluate_with_jacobians_times(const VectorView& q, const VectorView& v, double t,
                                     VectorOut Q, double a, double b, const MatrixView& X,
                                     MatrixOut Y) const override;
  /// Its work (never positive) is dissipated, in the energy account.
  WorkKind work_kind() const override { return WorkKind::Dissipation; }

 private:
  /// Q = -c (g . v) g and add_jacobians_times() on one expansion of theta at q.
  void set_force(const ScalarJointCoordinate::Expansion& x, const VectorView& v, VectorOut Q) const;
  void add_product(const ScalarJointCoordinate::Expansion& x, const VectorView& v, double a,
                   double b, const MatrixView& X, MatrixOut Y) const;

  const Constraint* joint_;
  int coordinate_;
  ScalarJointCoordinate theta_;
  double c_;
};

}  // namespace hamilton
