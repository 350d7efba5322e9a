#pragma once
// The pieces of the discrete null-space method with nodal reparametrization
// (docs/theory.md, "Reduced unknowns"; Betsch and Leyendecker 2005/2006)
// that bodies and joints supply, so that the reduced step
// (reduced_scheme.hpp) never looks inside them:
//
// - a MovableBody moves rigidly: its motion is a twist (the velocity of its
//   first three coordinates, the centre of mass, and an angular velocity),
//   its null-space block maps a twist to coordinate rates at ANY q (also at
//   a step midpoint, where directors are not orthonormal), and a finite
//   rigid motion updates its coordinates so that its own rows keep holding;
// - a TreeJoint, joining frame F on body A to frame M on body B, gives the
//   null space of its rows at any local q as a relative twist in its own
//   increments nu, and the finite relative motion that keeps its rows.
//
// Both are found by dynamic_cast, like JointCoordinates: a body or joint
// that does not supply the piece keeps its rows, with multipliers.

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

/// What a body's or joint's finite motion reads from its base
/// configuration (MovableBody::increment_start(), TreeJoint::motion_start()),
/// packed by each type as it needs (at most 18 numbers: a rigid body's
/// projected directors and their correction); opaque to the caller.
using MotionStart = Eigen::Matrix<double, 18, 1>;

/// A body whose configuration follows a rigid motion of space.
class MovableBody {
 public:
  virtual ~MovableBody() = default;
  /// 6 (velocity, angular velocity) or 3 (a point: velocity only).
  virtual int twist_count() const = 0;
  /// T(q), coordinate_count() x twist_count(): dq/dt = T(q) (v, w) at any q,
  /// with G_int(q) T(q) = 0 for the body's own rows.
  virtual void null_space_block(const VectorView& q, MatrixOut T) const = 0;
  /// out = T(q) W for twists W (twist_count() x cols), coordinate_count() x
  /// cols: by default by null_space_block() (a body of at most 12
  /// coordinates); a body whose block is mostly zeros and skew maps (the
  /// rigid body's) forms it without the dense product.
  virtual void null_space_times(const VectorView& q, const MatrixView& W, MatrixOut out) const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 6> T(q.size(), twist_count());
    null_space_block(q, T);
    out.noalias() = T.lazyProduct(W);
  }
  /// out = T(q)^T f and bound = |T(q)|^T s (twist_count() entries each): a
  /// generalized force f on the twist, and the same of its term sizes s >= 0
  /// (the reduced momentum rows and their sizes). By default by
  /// null_space_block(); the rigid body's by its block's structure.
  virtual void null_space_transpose_times(const VectorView& q, const VectorView& f,
                                          const VectorView& s, VectorOut out,
                                          VectorOut bound) const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 6> T(q.size(), twist_count());
    null_space_block(q, T);
    out.noalias() = T.transpose() * f;
    bound.noalias() = T.cwiseAbs().transpose() * s;
  }
  /// The increment dq of the motion x -> Q x + (translation taking the
  /// centre to centre + dx) from q, with dQ = Q - I: the centre moves by dx,
  /// the directors by dQ d_k (Q an exact rotation, so their orthonormality
  /// holds to round-off). Increments, not the moved q: a step's unknowns
  /// must resolve |dq| to its own round-off, not to that of |q|.
  void increment(const VectorView& q, const Matrix3& dQ, const Vector3& dx, VectorOut dq) const {
    MotionStart start;
    increment_start(q, start);
    increment_from(start, dQ, dx, dq);
  }
  /// increment() in two parts: what it reads from q (increment_start()),
  /// then the motion from there. The reduced step's evaluations of one step
  /// all move from the same base q: it takes the start once a step.
  virtual void increment_start(const VectorView& q, MotionStart& start) const = 0;
  virtual void increment_from(const MotionStart& start, const Matrix3& dQ, const Vector3& dx,
                              VectorOut dq) const = 0;
};

/// A joint that can be a tree edge of the reduced step.
class TreeJoint {
 public:
  virtual ~TreeJoint() = default;
  /// Its own increments nu: revolute 1, prismatic 1, spherical 3, fixed 0.
  virtual int tree_coordinate_count() const = 0;
  /// Side 0 (A, frame F) or 1 (B, frame M); nullptr for the world.
  virtual const Body* side_body(int side) const = 0;
  /// The frames' world origins p_F, p_M at local q.
  virtual void frame_origins(const VectorView& q, Vector3& p_F, Vector3& p_M) const = 0;
  /// The null space of the rows' Jacobian G(q) at ANY local q (a midpoint's
  /// directors are not orthonormal, and the rows need not hold there), as a
  /// relative motion: w_B - w_A = S nu and dp_M/dt - dp_F/dt = U_w w_A + U_nu nu,
  /// with dp/dt the rate of a frame origin under its body's twist. S is
  /// 3 x k, U_w 3 x 3, U_nu 3 x k (k = tree_coordinate_count()).
  virtual void relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                              MatrixOut U_nu) const = 0;
  /// The finite relative motion from the local q (rows holding) that keeps
  /// the rows: with A rotated by Q_A = I + dQ_A, B is rotated by Q_A R_rel
  /// (dR_rel = R_rel - I) and placed so that p_M - p_F changes by ds (which
  /// also takes out the round-off the rows had at q). Its derivative at
  /// nu = 0, dQ_A = 0 is relative_twist() at q: Newton's tangent.
  void relative_motion(const VectorView& q, const Matrix3& dQ_A, const VectorView& nu,
                       Matrix3& dR_rel, Vector3& ds) const {
    MotionStart start;
    motion_start(q, start);
    relative_motion_from(start, dQ_A, nu, dR_rel, ds);
  }
  /// relative_motion() in two parts, as MovableBody::increment(): what it
  /// reads from the local q, then the motion for dQ_A and nu from there.
  virtual void motion_start(const VectorView& q, MotionStart& start) const = 0;
  virtual void relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                    const VectorView& nu, Matrix3& dR_rel, Vector3& ds) const = 0;
  /// True when the rows are not quadratic and the joint supplies
  /// discrete_relative_twist(): quadratic rows have the discrete gradient
  /// Gd(q1, q2) = G(qm), so relative_twist(qm) annihilates it; other rows
  /// (the screw's helix) need the pair.
  virtual bool has_discrete_twist() const { return false; }
  /// The null space of the rows' discrete gradient Gd(q1, q2), in the form
  /// of relative_twist() with the frames and twists at qm = (q1 + q2) / 2:
  /// what the step's momentum rows are premultiplied with. Called only when
  /// has_discrete_twist().
  virtual void discrete_relative_twist(const VectorView& q1, const VectorView& q2, MatrixOut S,
                                       MatrixOut U_w, MatrixOut U_nu) const;
};

/// The tree-joint piece of a constraint, or nullptr.
inline const TreeJoint* tree_joint_of(const Constraint& c) {
  return dynamic_cast<const TreeJoint*>(&c);
}
/// The rigid-motion piece of a body, or nullptr.
inline const MovableBody* movable_body_of(const Body& b) {
  return dynamic_cast<const MovableBody*>(&b);
}

/// exp([theta]x) - I: the rotation by |theta| about theta (Rodrigues) less
/// the identity, accurate to round-off of its own size.
Matrix3 rotation_exp_increment(const Vector3& theta);
/// exp(angle [axis]x) - I for a unit axis.
Matrix3 rotation_increment_about(const Vector3& unit_axis, double angle);
/// The same with [unit_axis]x^2 given (a joint's axis over a step's evaluations).
Matrix3 rotation_increment_about(const Vector3& unit_axis, const Matrix3& axis_squared,
                                 double angle);

}  // namespace hamilton
