#pragma once
// Common ground of the standard joints: a frame F on body A and a frame M
// on body B (either may be on the world, written body == nullptr; not
// both), and the rows every joint is assembled from, all dot products of
// the frames' affine points and axes (bilinear_constraint.hpp):
//
//   point rows   (p_M - p_F) . e_i,  e_i the world axes       spherical
//   axis rows    z_F . x_M,  z_F . y_M                        z_M parallel to z_F
//   lock rows    x_F . y_M,  y_F . z_M,  z_F . x_M            R_FM = I (locally)
//   offset rows  (p_M - p_F) . e_k(F)                         no slide along F's axis k
//
// Every row is zero when the two frames coincide, so a model places the
// frames where they meet in the initial configuration. The local
// coordinates are (q_A, q_B), without the world.

#include <optional>
#include <string>
#include <string_view>

#include "bilinear_constraint.hpp"
#include "frame.hpp"
#include "joint_coordinates.hpp"
#include "scalar_joint_coordinate.hpp"

namespace hamilton {

/// The base of the standard joints: a frame F on body A, a frame M on body B.
class FrameJoint : public BilinearConstraint, public JointCoordinates {
 public:
  /// Frame F on body A (positions in m, body frame).
  const Frame& frame_A() const { return frame_A_; }
  /// Frame M on body B.
  const Frame& frame_B() const { return frame_B_; }
  /// How joint coordinate i is formed from the frames, when it is an angle
  /// about z_A or a displacement along an axis of A (ScalarJointCoordinate);
  /// none for the spherical and universal joints' angles.
  virtual std::optional<JointCoordinateForm> coordinate_form(int) const { return std::nullopt; }

 protected:
  /// `type` names the joint in messages. With `needs_axes`, a body without
  /// axes (a particle) is refused with a message that says why.
  FrameJoint(std::string name, std::string_view type, const Body* body_A,
             const FramePlacement& X_AF, const Body* body_B, const FramePlacement& X_BM,
             bool needs_axes);

  /// p_M - p_F (m) as an affine map of the local coordinates.
  AffineMap separation() const { return frame_B_.origin() - frame_A_.origin(); }
  /// Adds the three point rows (m): the origins coincide.
  void add_point_rows();
  /// Adds the two axis rows: z_M parallel to z_F.
  void add_axis_rows();
  /// Adds the three lock rows: the frames' axes aligned.
  void add_lock_rows();
  /// Adds one offset row (m): no slide along F's axis k (0, 1, 2).
  void add_offset_row(int k);

  /// A frame's origin, axes and their rates at (q, v).
  struct FrameState {
    Vector3 p, p_dot;        ///< origin (m, world) and its velocity (m/s)
    Vector3 e[3], e_dot[3];  ///< axes (unit, world) and their rates (1/s)
  };
  /// Frame f's state at local (q, v).
  FrameState state_of(const Frame& f, const VectorView& q, const VectorView& v) const;
  /// Frame F's state.
  FrameState state_A(const VectorView& q, const VectorView& v) const {
    return state_of(frame_A_, q, v);
  }
  /// Frame M's state.
  FrameState state_B(const VectorView& q, const VectorView& v) const {
    return state_of(frame_B_, q, v);
  }
  /// The angle of x_M about z_F, atan2(x_M . y_F, x_M . x_F), and its time derivative.
  static void angle_about_z(const FrameState& F, const FrameState& M, double& angle, double& rate);
  /// (p_M - p_F) . e_k(F) and its time derivative.
  static void offset_along(const FrameState& F, const FrameState& M, int k, double& value,
                           double& rate);

 private:
  Frame frame_A_, frame_B_;
};

}  // namespace hamilton
