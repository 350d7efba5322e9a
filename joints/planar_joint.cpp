#include "planar_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

PlanarJoint::PlanarJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                         const Body* body_B, const FramePlacement& X_BM)
    : FrameJoint(std::move(name), "planar", body_A, X_AF, body_B, X_BM, true) {
  add_axis_rows();
  add_offset_row(2);
}

std::string PlanarJoint::joint_coordinate_name(int i) const {
  static const char* names[] = {"x", "y", "angle"};
  return names[i];
}

void PlanarJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                    VectorOut rate) const {
  const FrameState A = state_A(q, v), B = state_B(q, v);
  offset_along(A, B, 0, position[0], rate[0]);
  offset_along(A, B, 1, position[1], rate[1]);
  angle_about_z(A, B, position[2], rate[2]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, planar) {
  using namespace hamilton;
  return frame_joint_type<PlanarJoint>(
      "planar", "M moves in the xy plane of F and turns about z (3 rows); coordinates x, y, angle",
      {true, true, 3}, true, {"planar"});
}
