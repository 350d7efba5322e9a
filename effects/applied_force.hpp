#pragma once
// A force f(t), given in world components, applied at a body point xi:
// x = B(xi) q, so its generalized force is Q = B^T f(t), independent of q and
// v (dQ/dq = dQ/dv = 0). Non-conservative: over a step the scheme evaluates
// it at the midpoint time, and its discrete work is f(tm) . (x2 - x1), booked
// as supplied in the energy account (Force's default work_kind).

#include "hamilton/force.hpp"
#include "time_function.hpp"

namespace hamilton {

class AppliedForce final : public Force {
 public:
  /// point_B in the body frame (m); the force in N. At most 12 body coordinates.
  AppliedForce(std::string name, const Body& body, const Vector3& point_B, TimeFunction3 force);

  std::string_view type() const override { return "force"; }
  /// f(t) in N.
  Vector3 force(double t) const { return value_at(f_, t); }

  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;

 private:
  using PointMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>;
  PointMap B_;
  TimeFunction3 f_;
};

}  // namespace hamilton
