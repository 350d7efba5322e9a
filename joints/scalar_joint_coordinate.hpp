#pragma once
// One scalar joint coordinate as a function of the joint's local
// coordinates, with everything an element acting on it needs: its gradient,
// Hessian and a discrete gradient. Joint springs, joint dampers, couplers
// (mimic) and prescribed motion are written on it.
//
// Two forms, both built from the frames' affine points and axes (frame.hpp):
//
//   displacement along axis k of frame F:  d = (p_M - p_F) . e_k(F)
//     bilinear in q, so the midpoint gradient is an exact discrete gradient;
//   angle of x_M about z_F:  theta = atan2(s, c),  s = x_M . y_F,  c = x_M . x_F
//     s and c are bilinear (the quadratic invariants of the relative
//     rotation), theta is not. Its discrete gradient is built on them:
//
//       Gd(q1, q2) = J_pi(qm)^T g_pi,   pi = (c, s),
//
//     where J_pi(qm) is the midpoint Jacobian of the invariants (exact:
//     J_pi(qm) dq = pi2 - pi1) and g_pi is the Gonzalez discrete gradient of
//     atan2 in the (c, s) plane (hamilton/discrete_gradient.hpp) for the
//     step's increment dtheta = atan2(c1 s2 - s1 c2, c1 c2 + s1 s2), the
//     angle from pi1 to pi2 the short way. So Gd . dq = dtheta exactly, for
//     any step and across theta = +-pi. Written on invariants of the relative
//     rotation, it is unchanged by a rotation of the whole system (momentum
//     conservation is kept).
//
// Angles are reported in (-pi, pi]; increment() is the unwrapped change over
// a step, which is what the discrete gradient reproduces.

#include <optional>
#include <string>
#include <vector>

#include "affine_map.hpp"
#include "hamilton/constraint.hpp"

namespace hamilton {

class Frame;

enum class JointCoordinateKind { Angle, Displacement };

/// How a frame joint's coordinate i is formed (FrameJoint::coordinate_form).
struct JointCoordinateForm {
  JointCoordinateKind kind;
  int axis = 2;  ///< for a displacement: along e_axis(F)
  /// For an angle: atan2(e_sin_M(M) . e_sin_F(F), e_cos_M(M) . e_cos_F(F)),
  /// by default x_M's angle about z_F; other axes give, e.g., a universal
  /// joint's two angles (universal_joint.hpp).
  int cos_F = 0, cos_M = 0, sin_F = 1, sin_M = 0;
};

class ScalarJointCoordinate {
 public:
  using LocalVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJointLocal, 1>;
  using LocalMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJointLocal, kMaxJointLocal>;

  /// Coordinate `index` of `joint` (joint_coordinate_name(index) names it).
  /// Throws ModelError naming the joint when it has no such coordinate of
  /// these two forms (revolute, in-plane revolute, prismatic, cylindrical,
  /// planar, screw and universal joints have them; spherical joints do not).
  ScalarJointCoordinate(const Constraint& joint, int index);
  /// The same for the element `owner` names (e.g. "effect 'k1'"): the
  /// joint's ModelError comes back prefixed with it.
  static ScalarJointCoordinate for_element(const std::string& owner, const Constraint& joint,
                                           int index);
  /// The same, on two frames directly (both in one joint's local coordinates).
  ScalarJointCoordinate(const Frame& F, const Frame& M, JointCoordinateForm form);

  JointCoordinateKind kind() const { return kind_; }
  bool is_angle() const { return kind_ == JointCoordinateKind::Angle; }
  Index local_size() const { return size_; }

  /// The gradient and Hessian at one q from one evaluation of the
  /// invariants, for an element that needs both (gradient() and
  /// add_hessian() below are written on it).
  class Expansion {
   public:
    /// d theta/dq
    const LocalVector& gradient() const { return g_; }
    /// (d2theta/dq2) v, without forming the Hessian.
    LocalVector hessian_times(const VectorView& v) const;
    /// H += scale d2theta/dq2.
    void add_hessian(double scale, MatrixOut H) const;
    /// Y += g_c w_c^T X + g_s w_s^T X + scale (d2theta/dq2) X, X of
    /// local_size() rows, g_c and g_s the gradients of the invariants c and
    /// s (w_s unused for a displacement, which has only c): a rank-two term
    /// on them and the Hessian times X in one pass over X's columns,
    /// without forming the Hessian (its rank-two part folds into the first
    /// term, the rest is the invariants' bilinear maps).
    void add_outer_and_hessian_times(const LocalVector& w_c, const LocalVector& w_s, double scale,
                                     const MatrixView& X, MatrixOut Y) const;
    /// Its rank-two term for a rank-one term w g^T (g = d theta/dq):
    /// w g^T = g_c (f_c w)^T + g_s (f_s w)^T.
    double cos_weight() const { return f_c_; }
    double sin_weight() const { return f_s_; }

   private:
    friend class ScalarJointCoordinate;
    const ScalarJointCoordinate* of_ = nullptr;
    double f_c_ = 1.0, f_s_ = 0.0;                 ///< d theta/d(c, s)
    double h_cc_ = 0.0, h_ss_ = 0.0, h_cs_ = 0.0;  ///< d2 theta/d(c, s)2 (angle only)
    LocalVector gc_, gs_, g_;                      ///< gradients of c, s and theta
  };
  Expansion expand(const VectorView& q) const;

  /// theta(q) in (-pi, pi] (rad), or d(q) (m).
  double value(const VectorView& q) const;
  /// theta(q2) - theta(q1) the short way (in (-pi, pi]), or d(q2) - d(q1).
  double increment(const VectorView& q1, const VectorView& q2) const;
  /// d theta/dq (local_size entries); the rate is gradient . v.
  void gradient(const VectorView& q, VectorOut out) const;
  double rate(const VectorView& q, const VectorView& v) const;
  /// H += scale d2theta/dq2.
  void add_hessian(const VectorView& q, double scale, MatrixOut H) const;
  /// Gd(q1, q2) with Gd . (q2 - q1) = increment(q1, q2) exactly.
  void discrete_gradient(const VectorView& q1, const VectorView& q2, VectorOut out) const;
  /// H += scale dGd/dq2.
  void add_discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double scale,
                                        MatrixOut H) const;
  /// Y += scale (dGd/dq2) X, X of local_size() rows, without forming it.
  void add_discrete_gradient_derivative_times(const VectorView& q1, const VectorView& q2,
                                              double scale, const MatrixView& X, MatrixOut Y) const;

 private:
  /// a . b with a, b affine in q: value, gradient b^T La + a^T Lb; its
  /// constant Hessian La^T Lb + Lb^T La is a.add_product_hessian(b).
  struct Bilinear {
    AffineMap a, b;
    double value(const VectorView& q) const { return a.value(q).dot(b.value(q)); }
    LocalVector gradient(const VectorView& q) const;
    /// value and gradient from one evaluation of a and b.
    double value_and_gradient(const VectorView& q, LocalVector& g) const;
    /// H v = La^T (Lb v) + Lb^T (La v).
    LocalVector hessian_times(const VectorView& v) const;
    /// y += scale H x = scale (La^T (Lb x) + Lb^T (La x)).
    void add_hessian_times(double scale, const VectorView& x, VectorOut y) const;
    /// out = La^T x + Lb^T y.
    void transpose_times(const Vector3& x, const Vector3& y, LocalVector& out) const;
  };
  static Bilinear bilinear(const AffineMap& a, const AffineMap& b);
  /// An angle's discrete gradient Gd = J_pi(qm)^T g_pi and its q2-derivative
  /// J_pi(qm)^T (dg_pi/dpi2) J_pi(q2) + (g_c H_c + g_s H_s) / 2, by parts.
  struct DiscreteAngle {
    LocalVector gc_m, gs_m, gc_2, gs_2;  ///< J_pi's rows at qm and at q2
    Eigen::Vector2d g;                   ///< g_pi
    Eigen::Matrix2d dg;                  ///< dg_pi/dpi2
  };
  DiscreteAngle discrete_angle(const VectorView& q1, const VectorView& q2) const;

  JointCoordinateKind kind_;
  Index size_;
  Bilinear c_;  ///< x_M . x_F (angle; JointCoordinateForm) or the displacement itself
  Bilinear s_;  ///< x_M . y_F (angle only)
  /// c and s share their first map (the same axis of M, as x_M . x_F and
  /// x_M . y_F): the products apply it once.
  bool shared_a_ = false;
};

}  // namespace hamilton
