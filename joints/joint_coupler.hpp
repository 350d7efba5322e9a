#pragma once
// A coupler (URDF's mimic): one row tying a follower joint coordinate to a
// leader joint coordinate,
//
//   g(q) = theta_f(q) - ratio theta_l(q) - offset = 0,
//
// wrapped into (-pi, pi] when the follower is an angle. The coordinates are
// ScalarJointCoordinates (angles about z_A, displacements along an axis of
// A) of two other joints, which keep their own rows.
//
// Why this form keeps the end-point scheme's energy exact: the scheme needs
// Gd(q1, q2) . dq = g(q2) - g(q1) for each row (THEORY.md section 3), and
// both ends of a step satisfy g = 0. Gd is the combination of the two
// coordinates' discrete gradients, Gd = Gd_f - ratio Gd_l, so
// Gd . dq = dtheta_f - ratio dtheta_l, the change of g over the step (the
// increments are unwrapped). For two displacements every term is bilinear
// and the midpoint gradient is exact (is_quadratic()); an angle is not a
// polynomial of the director coordinates (only its cosine and sine are
// bilinear), so the row uses the invariant-based discrete gradient of
// scalar_joint_coordinate.hpp rather than the midpoint gradient.
//
// Angles: the row is continuous on the whole circle when the ratio is an
// integer (a jump of 2 pi in either angle changes g by a multiple of 2 pi,
// removed by the wrap). With a non-integer ratio and an angle leader, the
// relation is many-valued on the circle: it holds while the leader angle
// stays inside (-pi, pi); a leader crossing pi makes the row jump, and the
// step that meets it fails with this joint named.
//
// The local coordinates are the distinct bodies of both joints, follower's
// first (up to four rigid bodies).

#include <vector>

#include "scalar_joint_coordinate.hpp"

namespace hamilton {

class JointCoupler final : public Constraint {
 public:
  // follower / leader: joints with a scalar coordinate (index: which one,
  // see ScalarJointCoordinate). Throws ModelError naming this joint for the
  // same coordinate on both sides or a ratio or offset that is not finite.
  JointCoupler(std::string name, const Constraint& follower, const Constraint& leader, double ratio,
               double offset, int follower_coordinate = 0, int leader_coordinate = 0);

  std::string_view type() const override { return "coupler"; }
  int rows() const override { return 1; }
  std::string row_label(int) const override;

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override;
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;

  double ratio() const { return ratio_; }
  double offset() const { return offset_; }

 private:
  // A joint coordinate and where its joint's local coordinates sit in ours.
  struct Side {
    ScalarJointCoordinate coordinate;
    std::vector<Index> index;  // local index of each of the joint's local coordinates
    std::string label;         // "joint.coordinate"
  };
  using Local = ScalarJointCoordinate::LocalVector;
  using LocalMatrix = ScalarJointCoordinate::LocalMatrix;
  Local gather(const Side& s, const VectorView& q) const;
  // out[index] += scale * part
  static void scatter_add(const Side& s, const Local& part, double scale, VectorOut out);
  static void scatter_add(const Side& s, const LocalMatrix& part, double scale, MatrixOut out);

  Side follower_, leader_;
  double ratio_, offset_;
};

}  // namespace hamilton
