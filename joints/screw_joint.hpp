#pragma once
// Screw (helical) joint: frame M turns about frame F's z axis by theta and
// advances along it by d = pitch * theta (pitch in m/rad; positive: a
// right-handed thread). 5 rows:
//
//   z_F . x_M = 0,  z_F . y_M = 0                  (z_M parallel to z_F)
//   (p_M - p_F) . x_F = 0,  (p_M - p_F) . y_F = 0  (p_M on F's z axis)
//   helix: pitch (c sin u - s cos u) = 0
//
// with c = x_M . x_F, s = x_M . y_F (the cosine and sine of theta) and
// u = (p_M - p_F) . z_F / pitch. The helix row is pitch sin(u - theta),
// zero when d = pitch theta, and written on (c, s, u) rather than on theta
// itself so that it needs no unwrapped angle: it is smooth through
// theta = +-pi and over any number of turns. (Its other zero, u - theta = pi,
// is half a turn's advance away.)
//
// The first four rows are bilinear; the helix row is not, and its discrete
// gradient is the Gonzalez one of f(c, s, u) in the invariants' space,
// carried to q by the invariants' midpoint Jacobian, which is exact for
// them (J(qm) dq = pi(q2) - pi(q1)): Gd . dq = g(q2) - g(q1) for any step.
// Joint coordinate: the angle theta in (-pi, pi].

#include <array>

#include "frame_joint.hpp"
#include "frame_tree_joint.hpp"

namespace hamilton {

class ScrewJoint final : public FrameJoint, public FrameTreeJoint {
 public:
  /// pitch: m/rad, finite and non-zero (ModelError naming the joint otherwise).
  ScrewJoint(std::string name, const Body* body_A, const FramePlacement& X_AF, const Body* body_B,
             const FramePlacement& X_BM, double pitch);
  std::string_view type() const override { return "screw"; }
  double pitch() const { return pitch_; }

  int rows() const override { return BilinearConstraint::rows() + 1; }
  /// The bilinear rows' constant terms; the helix row (the last) has none
  /// of its own (Constraint's default).
  double constant_terms(int r) const override {
    return r < BilinearConstraint::rows() ? BilinearConstraint::constant_terms(r) : 0.0;
  }
  std::string row_label(int r) const override;
  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return false; }
  bool has_constant_hessian() const override { return false; }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;

  // The reduced step's piece (frame_tree_joint.hpp; docs/theory.md, reduced
  // unknowns): one increment, the angle; the slide follows it.
  int tree_coordinate_count() const override { return 1; }
  /// The cylindrical's motions (turn about z_F, slide along x_F x y_F, U_w =
  /// -[s]x) combined so that the helix row's gradient annihilates them:
  /// S = z_F, U_nu = k (x_F x y_F), k = pitch where the rows hold.
  void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                      MatrixOut U_nu) const override;
  /// R_rel = exp(nu [z_F]x), s_new = (s . z_F + pitch (nu - e)) Q_A z_F, e
  /// the helix row's round-off at q (u - theta off its multiple of pi).
  void motion_start(const VectorView& q, MotionStart& start) const override;
  void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A, const VectorView& nu,
                            Matrix3& dR_rel, Vector3& ds) const override;
  /// The helix row is not quadratic: its discrete gradient's null space is
  /// relative_twist()'s with the Gonzalez gradient in (c, s, u) at the midpoint.
  bool has_discrete_twist() const override { return true; }
  void discrete_relative_twist(const VectorView& q1, const VectorView& q2, MatrixOut S,
                               MatrixOut U_w, MatrixOut U_nu) const override;

  int joint_coordinate_count() const override { return 1; }
  std::string joint_coordinate_name(int) const override { return "angle"; }
  std::optional<JointCoordinateForm> coordinate_form(int) const override {
    return JointCoordinateForm{JointCoordinateKind::Angle};
  }
  void joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                         VectorOut rate) const override;

 private:
  using LocalMatrix = ScalarJointCoordinate::LocalMatrix;
  using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJointLocal>;
  /// scale * (a . b), a and b affine in the local coordinates; constant Hessian H.
  struct Invariant {
    AffineMap a, b;
    double scale;
    LocalMatrix H;
  };
  /// pi = (c, s, u) at q, and its Jacobian (3 x local).
  Vector3 invariants(const VectorView& q, Jacobian3* J) const;
  /// f(pi) = pitch (c sin u - s cos u), its gradient and Hessian in pi.
  double f(const Vector3& pi) const;
  Vector3 f_gradient(const Vector3& pi) const;
  Matrix3 f_hessian(const Vector3& pi) const;
  /// The tree piece's twist at q whose rate of pi is normal to `grad` (in pi space).
  void twist_normal_to(const VectorView& q, const Vector3& grad, MatrixOut S, MatrixOut U_w,
                       MatrixOut U_nu) const;

  std::array<Invariant, 3> pi_;
  double pitch_;
};

}  // namespace hamilton
