#pragma once
// A rigid body in director coordinates (docs/theory.md, rigid bodies in directors; Betsch &
// Steinmann 2001): 12 coordinates
//
//   q = (phi, d1, d2, d3),
//
// phi the centre of mass in world coordinates, d_k the body frame's axes in
// world coordinates (the columns of R_WB). A body-frame point xi (origin at
// the body's reference point Bo, which need not be the centre of mass c) is
//
//   x(xi) = phi + sum_k (xi - c)_k d_k     ->  B(xi) = [I, (xi-c)_1 I, (xi-c)_2 I, (xi-c)_3 I],
//
// linear in q, and a body-fixed direction n is e(n) = sum_k n_k d_k. The
// kinetic energy is T = 1/2 m |dphi/dt|^2 + 1/2 sum_ij E_ij (dd_i/dt . dd_j/dt)
// with the Euler tensor E = 1/2 tr(J) I - J = integral rho xi xi^T (J the
// inertia about the centre of mass in body axes): the mass matrix
// blockdiag(m I3, E (x) I3) is constant. Six quadratic internal rows
// d_i . d_j - delta_ij = 0 keep the directors orthonormal.
//
// Inertia that the directors cannot carry is refused at construction, with
// the body's name: a zero principal moment (a line of mass, e.g. a thin rod
// about its own axis) leaves E with two zero eigenvalues, and a lamina
// (J1 + J2 = J3) leaves one; either makes M singular, so the spin the zero
// directions would carry is undetermined. Give the body a small thickness
// (docs/theory.md, scenes gives rods r = 0.001 m, axial inertia m r^2 / 2).

#include <optional>

#include "hamilton/body.hpp"
#include "hamilton/null_space.hpp"

namespace hamilton {

/// Which point a given inertia tensor is taken about.
enum class InertiaReference {
  CentreOfMass,  ///< J itself
  BodyOrigin,    ///< J_o about the body frame's origin: J = J_o - m (|c|^2 I - c c^T)
};

/// A pose of the body frame in the world: origin position and rotation.
struct Pose {
  Vector3 p_WBo = Vector3::Zero();     ///< m, world
  Matrix3 R_WB = Matrix3::Identity();  ///< columns: body axes in world
};

class RigidBody final : public Body, public MovableBody {
 public:
  /// mass (kg), centre of mass c = p_BoBcm_B (m, body frame), inertia tensor
  /// (kg m^2, body axes, symmetric, off-diagonal entries allowed) about the
  /// point `about` says. Throws ModelError, naming the body, for non-finite
  /// values, mass <= 0, an asymmetric or indefinite tensor, one violating
  /// the triangle inequality J1 + J2 >= J3 of its principal moments (relative
  /// tolerance kInertiaTolerance), or one whose Euler tensor is singular (see
  /// the header comment).
  RigidBody(std::string name, double mass, const Vector3& centre_of_mass_B,
            const Matrix3& inertia_B, InertiaReference about = InertiaReference::CentreOfMass);

  /// Relative tolerance (of tr J) of the symmetry, definiteness, triangle and
  /// singularity tests.
  static constexpr double kInertiaTolerance = 1e-10;

  std::string_view type() const override { return "rigid_body"; }
  int coordinate_count() const override { return 12; }
  /// "x", "y", "z" (the centre of mass), then "d1_x" ... "d3_z".
  std::string coordinate_name(int i) const override;
  const Matrix& mass_matrix() const override { return mass_matrix_; }
  double mass() const override { return mass_; }
  /// c in the body frame: point_map(c) maps q to phi.
  Vector3 centre_of_mass() const override { return c_; }
  Matrix point_map(const Vector3& xi_B) const override;
  bool has_extent() const override { return true; }
  /// e(n) = D(n) q = sum_k n_k d_k: D = [0, n_1 I, n_2 I, n_3 I], 3 x 12.
  Matrix direction_map(const Vector3& n_B) const override;
  /// One constraint "<name>.directors" with 6 rows d_i . d_j - delta_ij
  /// (i <= j: 11, 12, 13, 22, 23, 33), quadratic, exact Hessians.
  std::vector<std::unique_ptr<Constraint>> internal_constraints() const override;

  /// --- the reduced step's piece (null_space.hpp; docs/theory.md, reduced unknowns)
  int twist_count() const override { return 6; }
  /// T(q) = [I 0; 0 -[d1]x; 0 -[d2]x; 0 -[d3]x]: dd_k/dt = w x d_k. Each row
  /// d_i . d_j's rate is w . (d_j x d_i + d_i x d_j) = 0 for ANY directors,
  /// so G_int(q) T(q) = 0 at a midpoint too.
  void null_space_block(const VectorView& q, MatrixOut T) const override;
  /// (v, w x d_1, w x d_2, w x d_3) per twist: the block's product by its
  /// structure (the same products and sums, without its zeros).
  void null_space_times(const VectorView& q, const MatrixView& W, MatrixOut out) const override;
  /// (f_x, sum_k d_k x f_k) and (s_x, sum_k |[d_k]x| s_k): the block's
  /// products without its zeros.
  void null_space_transpose_times(const VectorView& q, const VectorView& f, const VectorView& s,
                                  VectorOut out, VectorOut bound) const override;
  /// dq = (dx, dQ d1, dQ d2, dQ d3), the directors projected first: the
  /// start holds D = [d1 d2 d3] and its projection's correction C.
  void increment_start(const VectorView& q, MotionStart& start) const override;
  void increment_from(const MotionStart& start, const Matrix3& dQ, const Vector3& dx,
                      VectorOut dq) const override;

  const Matrix3& inertia() const { return J_; }  // about the centre of mass, body axes
  const Matrix3& euler_tensor() const { return E_; }

  /// --- set-up helpers: body coordinates from a pose and its rates ---------
  /// q = (p_WBo + R c, R e_1, R e_2, R e_3).
  Vector coordinates(const Pose& X_WB) const;
  /// Rates from the velocity of the body frame ORIGIN (not the centre of
  /// mass) and the angular velocity, both in world: dphi/dt = v_WBo + w x (R c),
  /// dd_k/dt = w x d_k.
  Vector rates(const Pose& X_WB, const Vector3& v_WBo, const Vector3& w_WB) const;

  /// --- read-back from the body's 12 coordinates q and rates v -------------
  static Matrix3 orientation(const VectorView& q);     ///< [d1 d2 d3]
  Vector3 origin_position(const VectorView& q) const;  ///< phi - R c
  Vector3 origin_velocity(const VectorView& v) const;  ///< dphi/dt - [dd1 dd2 dd3] c
  /// w = 1/2 sum_k d_k x dd_k/dt: exact when dd_k/dt = w x d_k and the
  /// directors are orthonormal (sum_k d_k x (w x d_k) = 3w - w = 2w); for
  /// rates off that tangent space it is their skew-symmetric part.
  static Vector3 angular_velocity(const VectorView& q, const VectorView& v);
  /// About the world origin: L = m phi x dphi/dt + sum_ij E_ij d_i x dd_j/dt
  /// (the integral of rho x(xi) x dx/dt, cross terms vanishing because phi is
  /// the centre of mass). On the tangent space it equals
  /// m phi x dphi/dt + R J R^T w.
  Vector3 angular_momentum(const VectorView& q, const VectorView& v) const;

  /// The pose the model gave for t = 0, when it came from a model file: joint
  /// builders use it to turn world anchors and axes into body frames.
  const std::optional<Pose>& initial_pose() const { return initial_pose_; }
  void set_initial_pose(const Pose& X_WB) { initial_pose_ = X_WB; }

 private:
  double mass_;
  Vector3 c_;
  Matrix3 J_;  ///< about the centre of mass
  Matrix3 E_;
  Matrix mass_matrix_;
  std::optional<Pose> initial_pose_;
};

}  // namespace hamilton
