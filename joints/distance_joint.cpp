#include "distance_joint.hpp"

#include <cmath>
#include <sstream>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {
FramePlacement at(const Vector3& p) { return {p, Matrix3::Identity()}; }

double checked_length(const std::string& name, double length) {
  if (!(std::isfinite(length) && length > 0.0)) {
    std::ostringstream s;
    s << "joint '" << name << "' (distance): length must be positive and finite (got " << length
      << " m); for coincident points use a spherical joint";
    throw ModelError(s.str());
  }
  return length;
}
}  // namespace

DistanceJoint::DistanceJoint(std::string name, const Body* body_A, const Vector3& point_A,
                             const Body* body_B, const Vector3& point_B, double length)
    : FrameJoint(name, "distance", body_A, at(point_A), body_B, at(point_B), false),
      length_(checked_length(name, length)) {
  const AffineMap r = separation();
  add_row(r, r, length_ * length_, "squared distance - L^2");
}

}  // namespace hamilton
