#pragma once
// Rotation matrices from the parametrisations a model gives (roll-pitch-yaw,
// axis-angle, a frame around an axis), and back to a rotation vector.
// Everything here is set-up or output code, not the per-step path.

#include "hamilton/types.hpp"

namespace hamilton {

/// URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll), angles in rad (fixed axes
/// x, then y, then z).
Matrix3 rotation_from_rpy(double roll, double pitch, double yaw);

/// Rotation by `angle` (rad, right-handed) about `axis`, which need not be a
/// unit vector. Throws ModelError when the axis is zero or not finite.
Matrix3 rotation_from_axis_angle(const Vector3& axis, double angle);

/// A right-handed orthonormal frame (columns x, y, z) whose z is `axis`
/// normalised. x is the first of the coordinate axes e_x, e_y, e_z least
/// aligned with z, made perpendicular to z; y = z x x. Deterministic, so two
/// frames built around the same axis coincide; around (0, -1, 0) it gives
/// x = e_x, y = e_z, exactly. Throws ModelError for a zero axis.
Matrix3 frame_around_axis(const Vector3& axis);

/// |R^T R - I| and det R: true when R is a rotation to within `tolerance`.
bool is_rotation(const Matrix3& R, double tolerance);

/// The rotation closest to M in the Frobenius norm (polar factor via SVD),
/// for matrices given to a few digits short of double precision.
Matrix3 nearest_rotation(const Matrix3& M);

/// Rotation vector theta = angle * axis of R, |theta| in [0, pi].
Vector3 rotation_vector(const Matrix3& R);

/// For a rotation R(t) = exp([theta]x) with dR/dt = [w]x R (w expressed in the
/// frame R maps into), d theta/dt = J_l^-1(theta) w with the inverse left
/// Jacobian of SO(3):
///   J_l^-1 = I - [theta]x / 2 + (1/|theta|^2 - (1 + cos|theta|) / (2 |theta| sin|theta|))
///   [theta]x^2,
/// singular at |theta| = pi (where the rotation vector itself jumps).
Matrix3 rotation_vector_rate_map(const Vector3& theta);

/// [a]x, the cross-product matrix: [a]x b = a x b.
Matrix3 cross_matrix(const Vector3& a);

}  // namespace hamilton
