#include "in_plane_revolute_joint.hpp"

#include "frame_yaml.hpp"

namespace hamilton {

InPlaneRevolute::InPlaneRevolute(std::string name, const Body* body_A, const FramePlacement& X_AF,
                                 const Body* body_B, const FramePlacement& X_BM)
    : HingeJoint(std::move(name), "in_plane_revolute", body_A, X_AF, body_B, X_BM, true) {
  add_offset_row(0);
  add_offset_row(1);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, in_plane_revolute) {
  using namespace hamilton;
  return frame_joint_type<InPlaneRevolute>("in_plane_revolute",
                                           "a hinge about z holding only the in-plane motion (2 "
                                           "rows), for planar loops; coordinate the angle",
                                           {true, true, 1}, true);
}
