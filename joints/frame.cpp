#include "frame.hpp"

#include <sstream>

#include "hamilton/errors.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

Frame::Frame(const Body* body, const FramePlacement& X_BF, Index offset, Index local_size)
    : body_(body), X_BF_(X_BF) {
  if (!X_BF.p_BF.allFinite()) throw ModelError("a joint frame position must be finite");
  if (!is_rotation(X_BF.R_BF, 1e-9))
    throw ModelError("a joint frame orientation must be a rotation matrix (orthonormal, det +1)");
  if (!body) {
    origin_ = AffineMap::constant(X_BF.p_BF, local_size);
    for (int k = 0; k < 3; ++k) axes_[k] = AffineMap::constant(X_BF.R_BF.col(k), local_size);
    return;
  }
  const Index n = body->coordinate_count();
  if (offset < 0 || offset + n > local_size || local_size > kMaxJointLocal)
    throw std::logic_error("Frame: body coordinates outside the joint's local vector");
  origin_ = AffineMap::constant(Vector3::Zero(), local_size);
  for (auto& a : axes_) a = AffineMap::constant(Vector3::Zero(), local_size);
  if (!body->has_extent()) {
    if (X_BF.p_BF.norm() != 0.0) {
      std::ostringstream s;
      s << describe() << " is a " << body->type()
        << " and has no extent: a joint frame on it sits at its position, [0, 0, 0]";
      throw ModelError(s.str());
    }
    has_axes_ = false;
  }
  origin_.L.middleCols(offset, n) = body->point_map(X_BF.p_BF);
  origin_.index_blocks();
  if (!has_axes_) return;
  for (int k = 0; k < 3; ++k) {
    axes_[k].L.middleCols(offset, n) = body->direction_map(X_BF.R_BF.col(k));
    axes_[k].index_blocks();
  }
}

std::string Frame::describe() const {
  if (!body_) return "the world";
  std::ostringstream s;
  s << "body '" << body_->name() << "'";
  return s.str();
}

}  // namespace hamilton
