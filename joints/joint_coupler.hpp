#pragma once
// A coupler (URDF's mimic): one row tying a follower joint coordinate to a
// leader joint coordinate,
//
//   g(q) = theta_f(q) - ratio theta_l(q) - offset = 0,
//
// wrapped into (-P/2, P/2] when the follower is an angle. The coordinates are
// ScalarJointCoordinates (angles about z_A, displacements along an axis of
// A) of two other joints, which keep their own rows.
//
// Why this form keeps the end-point scheme's energy exact: the scheme needs
// Gd(q1, q2) . dq = g(q2) - g(q1) for each row (docs/theory.md, why energy is exact), and
// both ends of a step satisfy g = 0. Gd is the combination of the two
// coordinates' discrete gradients, Gd = Gd_f - ratio Gd_l, so
// Gd . dq = dtheta_f - ratio dtheta_l, the change of g over the step (the
// increments are unwrapped). For two displacements every term is bilinear
// and the midpoint gradient is exact (is_quadratic()); an angle is not a
// polynomial of the director coordinates (only its cosine and sine are
// bilinear), so the row uses the invariant-based discrete gradient of
// scalar_joint_coordinate.hpp rather than the midpoint gradient.
//
// Angles: the angles are reported in (-pi, pi], so g must not see their
// jumps of 2 pi. A follower's jump changes g by 2 pi; a leader's by
// ratio 2 pi, which for ratio = p/k (k the smallest such denominator) is a
// multiple of 2 pi / k. The wrap period P is therefore 2 pi / k: the row is
// continuous on the whole circle for integer ratios (k = 1) and for the
// fractions of gear trains (1/2, 2/3, 3/4, ...; k <= 4 is looked for), with no
// state to carry. Energy stays exact: g = 0 at both step ends means
// dtheta_f - ratio dtheta_l is a multiple of P, zero unless the step jumps
// to another branch theta_f = ratio theta_l + offset + j P, which needs a
// follower motion of P (>= 90 deg) beyond the relation in one step. The
// branches do exist: an initial follower more than P/2 off the relation is
// projected onto the nearest branch. Other ratios (and a displacement
// follower on an angle leader, a rack on a pinion) are many-valued on the
// circle: the relation holds while the leader angle stays inside (-pi, pi),
// and the step that takes the leader through pi fails (Newton cannot
// follow the jump); a warning at construction says so.
//
// The local coordinates are the distinct bodies of both joints, follower's
// first (up to four rigid bodies).

#include <vector>

#include "scalar_joint_coordinate.hpp"

namespace hamilton {

class JointCoupler final : public Constraint {
 public:
  /// follower / leader: joints with a scalar coordinate (index: which one,
  /// see ScalarJointCoordinate). Throws ModelError naming this joint for the
  /// same coordinate on both sides or a ratio or offset that is not finite.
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
  /// Side by side from the coordinates' own products: no local_size() square.
  bool has_discrete_gradient_derivative_times() const override { return true; }
  void add_discrete_gradient_derivative_times(const VectorView& q1, const VectorView& q2, double t,
                                              const VectorView& mu, const MatrixView& X,
                                              MatrixOut Y) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;

  double ratio() const { return ratio_; }
  double offset() const { return offset_; }
  /// The joints whose coordinates it ties, and which coordinates.
  const Constraint& follower() const { return *follower_joint_; }
  const Constraint& leader() const { return *leader_joint_; }
  int follower_coordinate() const { return follower_coordinate_; }
  int leader_coordinate() const { return leader_coordinate_; }

 private:
  /// A joint coordinate and where its joint's local coordinates sit in ours.
  struct Side {
    ScalarJointCoordinate coordinate;
    std::vector<Index> index;  ///< local index of each of the joint's local coordinates
    std::string label;         ///< "joint.coordinate"
  };
  using Local = ScalarJointCoordinate::LocalVector;
  using LocalMatrix = ScalarJointCoordinate::LocalMatrix;
  Local gather(const Side& s, const VectorView& q) const;
  /// out[index] += scale * part
  static void scatter_add(const Side& s, const Local& part, double scale, VectorOut out);
  static void scatter_add(const Side& s, const LocalMatrix& part, double scale, MatrixOut out);

  const Constraint* follower_joint_;
  const Constraint* leader_joint_;
  int follower_coordinate_, leader_coordinate_;
  Side follower_, leader_;
  double ratio_, offset_;
  double period_ = 0.0;  ///< g is wrapped modulo this (rad); 0: not wrapped
};

}  // namespace hamilton
