#pragma once
// The tree-joint piece (hamilton/null_space.hpp) common to frame joints: the
// bodies on either side and the frames' origins, and the motions the joints
// share. Each joint type adds its own null-space block and relative motion
// (docs/theory.md, reduced unknowns).

#include <Eigen/Geometry>

#include "frame.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

class FrameTreeJoint : public TreeJoint {
 public:
  const Body* side_body(int side) const override { return side == 0 ? F_.body() : M_.body(); }
  void frame_origins(const VectorView& q, Vector3& p_F, Vector3& p_M) const override {
    p_F = value_at(F_.origin(), q);
    p_M = value_at(M_.origin(), q);
  }

 protected:
  /// F and M: the joint's frames (members of the joint, which outlive this).
  FrameTreeJoint(const Frame& F, const Frame& M)
      : F_(F), M_(M), separation_(M.origin() - F.origin()) {}

  /// a(q): a body's frame maps are scaled identities (affine_map.hpp), so
  /// a few scaled 3-vectors of q; the reduced step evaluates the frames
  /// several times per Newton iteration.
  static Vector3 value_at(const AffineMap& a, const VectorView& q) { return a.value(q); }
  /// s = p_M - p_F at local q.
  Vector3 frame_separation(const VectorView& q) const {
    return value_at(M_.origin(), q) - value_at(F_.origin(), q);
  }
  /// s by the one map of the difference, whose round-off is that of s, not
  /// of the origins' sizes: what a finite motion takes out (ds = -s).
  Vector3 separation_at(const VectorView& q) const { return value_at(separation_, q); }
  /// -[s]x: the rate of s when both frames turn with w_A. Rows that are dot
  /// products of s and F's axes keep their value under that common rotation
  /// at ANY q (orthonormal or not), so it is their U_w.
  static Matrix3 common_rotation_of(const Vector3& s) { return -cross_matrix(s); }
  /// ds of the finite slide that puts M's origin on F's rotated z axis at
  /// (s . z_F + d): s_new = (s . z_F + d) Q_A z_F, in increments (it also
  /// takes out the round-off of the rows s . x_F, s . y_F at q).
  static Vector3 slide_along(const Vector3& z, const Vector3& s, const Matrix3& dQ_A, double d) {
    const double sigma = s.dot(z);
    return (sigma * z - s) + d * z + (sigma + d) * (dQ_A * z);
  }

  /// A motion start's first six numbers: z_F (0-2) and s (3-5), what
  /// slide_along() reads (the sliding joints' starts begin so).
  void slide_start(const VectorView& q, MotionStart& start) const {
    start.segment<3>(0) = value_at(F_.axis(2), q);
    start.segment<3>(3) = frame_separation(q);
  }
  /// slide_along() from such a start.
  static Vector3 slide_from(const MotionStart& start, const Matrix3& dQ_A, double d) {
    return slide_along(start.segment<3>(0), start.segment<3>(3), dQ_A, d);
  }

  const Frame& F_;
  const Frame& M_;
  AffineMap separation_;  // p_M - p_F
};

}  // namespace hamilton
