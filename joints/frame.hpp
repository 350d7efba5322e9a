#pragma once
// A joint frame ("marker"): a point and three axes fixed on a body, or on
// the world. Its world origin p_WF and axes e_k (x, y, z of F in world) are
// affine maps of the joint's local coordinates, built from the body's point
// map, p_WF = B(p_BF) q, and direction map, e_k = D(R_BF e_k) q; on the
// world they are constants. Joints are written on frames only, so a joint
// never looks inside a body (docs/architecture.md, "The core idea").
//
// A body without extent (a particle) carries a frame at its position only,
// and no axes: joints that need axes refuse it (see has_axes()).

#include <string>

#include "affine_map.hpp"
#include "hamilton/body.hpp"

namespace hamilton {

/// X_BF: where frame F sits in its body's frame B (for the world: in world
/// coordinates). The columns of R_BF are F's axes in B.
struct FramePlacement {
  Vector3 p_BF = Vector3::Zero();      ///< m
  Matrix3 R_BF = Matrix3::Identity();  ///< a rotation
};

class Frame {
 public:
  /// `body` == nullptr: the world. The body's coordinates occupy
  /// [offset, offset + coordinate_count) of the joint's local vector of size
  /// local_size. Throws ModelError for a placement that is not finite or not
  /// a rotation, and for a particle frame away from the particle.
  Frame(const Body* body, const FramePlacement& X_BF, Index offset, Index local_size);

  const Body* body() const { return body_; }
  bool on_world() const { return body_ == nullptr; }
  /// False on a body without extent (a particle): it has a position, no axes.
  bool has_axes() const { return has_axes_; }
  const FramePlacement& placement() const { return X_BF_; }
  /// "body 'rod'" or "the world", for messages.
  std::string describe() const;

  const AffineMap& origin() const { return origin_; }      // p_WF(q)
  const AffineMap& axis(int k) const { return axes_[k]; }  // e_k(q), k = 0 (x), 1 (y), 2 (z)

 private:
  const Body* body_;
  FramePlacement X_BF_;
  bool has_axes_ = true;
  AffineMap origin_;
  AffineMap axes_[3];
};

}  // namespace hamilton
