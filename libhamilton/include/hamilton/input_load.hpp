#pragma once
// A load the host application sets between steps: a force at a body point
// and a torque on the body, both in world components, held constant over
// each step. This is the embedding API's generalized-force hook, e.g. for a
// controller in the loop (apps/examples/urdf_pd_control.cpp).
//
// Generalized force, written on the body's point map like the applied
// force and torque effects (effects/applied_force.hpp, applied_torque.hpp):
//
//   Q = B(p)^T F + 1/2 sum_k D_k^T (tau x D_k q),  D_k = B(c + e_k) - B(c),
//
// so dQ/dq = 1/2 sum_k D_k^T [tau]x D_k and dQ/dv = 0.
//
// The value lives in the element, so a System holding an InputLoad belongs
// to one simulation at a time (several threads each need their own System).

#include <array>

#include "hamilton/body.hpp"
#include "hamilton/force.hpp"

namespace hamilton {

class InputLoad final : public Force {
 public:
  /// A load on `body`; the force acts at `point_B` (m, body frame). Starts at zero.
  InputLoad(std::string name, const Body& body, const Vector3& point_B = Vector3::Zero());

  std::string_view type() const override { return "input_load"; }
  /// Sets the force (N, world) and torque (N m, world) for the next steps.
  /// Throws ModelError for a non-finite value, or a torque on a body without
  /// extent (a particle has no orientation).
  void set(const Vector3& force, const Vector3& torque = Vector3::Zero());
  /// The force now applied, N, world.
  const Vector3& force() const { return force_; }
  /// The torque now applied, N m, world.
  const Vector3& torque() const { return torque_; }

  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;

 private:
  using PointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>;
  PointMap B_;                 ///< x(point) = B q
  std::array<PointMap, 3> D_;  ///< body axes d_k = D_k q (extent only)
  bool has_extent_;
  Vector3 force_ = Vector3::Zero();
  Vector3 torque_ = Vector3::Zero();
};

}  // namespace hamilton
