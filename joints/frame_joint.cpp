#include "frame_joint.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};

std::string joint_prefix(const std::string& name, std::string_view type) {
  std::ostringstream s;
  s << "joint '" << name << "' (" << type << "): ";
  return s.str();
}

std::vector<const Body*> joint_bodies(const std::string& name, std::string_view type, const Body* A,
                                      const Body* B) {
  if (!A && !B)
    throw ModelError(joint_prefix(name, type) + "both sides are the world; one must be a body");
  if (A == B)
    throw ModelError(joint_prefix(name, type) + "joins body '" + A->name() +
                     "' to itself; give two different bodies (or the world)");
  const Index n = (A ? A->coordinate_count() : 0) + (B ? B->coordinate_count() : 0);
  if (n > kMaxJointLocal) {
    std::ostringstream s;
    s << joint_prefix(name, type) << "its bodies have " << n << " coordinates; at most "
      << kMaxJointLocal << " (two rigid bodies) are supported";
    throw ModelError(s.str());
  }
  std::vector<const Body*> out;
  if (A) out.push_back(A);
  if (B) out.push_back(B);
  return out;
}

Frame make_frame(const std::string& name, std::string_view type, const char* side, const Body* body,
                 const FramePlacement& X, Index offset, Index local_size, bool needs_axes) {
  std::optional<Frame> f;
  try {
    f.emplace(body, X, offset, local_size);
  } catch (const ModelError& e) {
    std::ostringstream s;
    s << joint_prefix(name, type) << "frame on side " << side << ": " << e.what();
    throw ModelError(s.str());
  }
  if (needs_axes && !f->has_axes()) {
    std::ostringstream s;
    s << "joint '" << name << "' (" << type << ") needs the axes of its frames, but "
      << f->describe() << " (side " << side << ") is a " << body->type()
      << ", which has a position and no axes; use a spherical or distance joint, or a rigid body";
    throw ModelError(s.str());
  }
  return *f;
}

Index size_of(const Body* b) { return b ? b->coordinate_count() : 0; }

}  // namespace

FrameJoint::FrameJoint(std::string name, std::string_view type, const Body* body_A,
                       const FramePlacement& X_AF, const Body* body_B, const FramePlacement& X_BM,
                       bool needs_axes)
    : BilinearConstraint(name, joint_bodies(name, type, body_A, body_B)),
      frame_A_(make_frame(name, type, "A", body_A, X_AF, 0, size_of(body_A) + size_of(body_B),
                          needs_axes)),
      frame_B_(make_frame(name, type, "B", body_B, X_BM, size_of(body_A),
                          size_of(body_A) + size_of(body_B), needs_axes)) {}

void FrameJoint::add_point_rows() {
  const AffineMap r = separation();
  for (int i = 0; i < 3; ++i)
    add_row(r, AffineMap::constant(Vector3::Unit(i), r.local_size()), 0.0,
            std::string("position, world ") + kAxisNames[i]);
}

void FrameJoint::add_axis_rows() {
  add_row(frame_A_.axis(2), frame_B_.axis(0), 0.0, "axis, z_A . x_B");
  add_row(frame_A_.axis(2), frame_B_.axis(1), 0.0, "axis, z_A . y_B");
}

void FrameJoint::add_lock_rows() {
  add_row(frame_A_.axis(0), frame_B_.axis(1), 0.0, "orientation lock, x_A . y_B");
  add_row(frame_A_.axis(1), frame_B_.axis(2), 0.0, "orientation lock, y_A . z_B");
  add_row(frame_A_.axis(2), frame_B_.axis(0), 0.0, "orientation lock, z_A . x_B");
}

void FrameJoint::add_offset_row(int k) {
  add_row(
      separation(), frame_A_.axis(k), 0.0,
      std::string("offset along ") + kAxisNames[k] + "_A, (p_B - p_A) . " + kAxisNames[k] + "_A");
}

FrameJoint::FrameState FrameJoint::state_of(const Frame& f, const VectorView& q,
                                            const VectorView& v) const {
  FrameState s;
  s.p = f.origin().value(q);
  s.p_dot = f.origin().rate(v);
  for (int k = 0; k < 3; ++k) {
    s.e[k] = f.axis(k).value(q);
    s.e_dot[k] = f.axis(k).rate(v);
  }
  return s;
}

void FrameJoint::angle_about_z(const FrameState& F, const FrameState& M, double& angle,
                               double& rate) {
  // angle = atan2(s, c), s = x_M . y_F, c = x_M . x_F: d angle = (c ds - s dc) / (c^2 + s^2).
  const double s = M.e[0].dot(F.e[1]);
  const double c = M.e[0].dot(F.e[0]);
  const double ds = M.e_dot[0].dot(F.e[1]) + M.e[0].dot(F.e_dot[1]);
  const double dc = M.e_dot[0].dot(F.e[0]) + M.e[0].dot(F.e_dot[0]);
  angle = std::atan2(s, c);
  rate = (c * ds - s * dc) / (c * c + s * s);
}

void FrameJoint::offset_along(const FrameState& F, const FrameState& M, int k, double& value,
                              double& rate) {
  const Vector3 r = M.p - F.p;
  const Vector3 r_dot = M.p_dot - F.p_dot;
  value = r.dot(F.e[k]);
  rate = r_dot.dot(F.e[k]) + r.dot(F.e_dot[k]);
}

}  // namespace hamilton
