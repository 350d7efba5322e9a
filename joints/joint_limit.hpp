#pragma once
// Stops on one coordinate of a joint (a revolute's angle, a prismatic's
// displacement): two unilateral rows,
//
//   phi_lower = theta(q) - lower >= 0,     phi_upper = upper - theta(q) >= 0,
//
// theta the joint coordinate of ScalarJointCoordinate, whose discrete
// gradient Gd . (q2 - q1) = theta(q2) - theta(q1) makes the energy identity
// of the step exact for them too (docs/theory.md, unilateral constraints).
// An angle is measured from the middle of [lower, upper], wrapped into
// (mid - pi, mid + pi], so that a range wider than (-pi, pi] (the Panda's
// joint 6: -0.02 .. 3.75 rad) is continuous everywhere between its stops.

#include "hamilton/constraint.hpp"
#include "joints/scalar_joint_coordinate.hpp"

namespace hamilton {

class JointLimit final : public Constraint {
 public:
  /// Coordinate `coordinate` of `joint` between lower and upper (rad or m,
  /// lower < upper; an angle's range under 2 pi); restitution e in [0, 1].
  JointLimit(std::string name, const Constraint& joint, int coordinate, double lower, double upper,
             double restitution);

  std::string_view type() const override { return "joint_limit"; }
  int rows() const override { return 2; }
  std::string row_label(int r) const override;
  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  // Claimed non-quadratic for both forms: the discrete gradient is always
  // ScalarJointCoordinate's (for a displacement it is the midpoint one).
  bool is_quadratic() const override { return false; }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;
  bool is_unilateral() const override { return true; }
  double restitution(int) const override { return restitution_; }

  double lower() const { return lower_; }
  double upper() const { return upper_; }
  /// The coordinate as the limits see it (rad or m), continuous inside the range.
  double coordinate(const VectorView& q) const;

 private:
  ScalarJointCoordinate theta_;
  std::string joint_;
  double lower_, upper_, restitution_;
};

class YamlMap;
class YamlField;
/// The coordinate of `joint` a limit entry names (`coordinate: NAME`, or the
/// joint's only one); fails at the field otherwise.
int limited_coordinate(YamlMap& node, const Constraint& joint, const YamlField& joint_field);

}  // namespace hamilton
