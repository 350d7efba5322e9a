#pragma once
// A torque tau(t), in world components, applied to a body with orientation.
//
// Written on the body's point map only, so it works for any body whose
// points map linearly (a director rigid body): the body's unit directions
// are d_k = x(c + e_k) - x(c) = D_k q with D_k = B(c + e_k) - B(c), c the
// centre of mass, e_k the body axes. An infinitesimal rotation dtheta moves
// them by dd_k = dtheta x d_k, and for orthonormal d_k
// sum_k d_k x dd_k = 2 dtheta, so the virtual work tau . dtheta is
//
//   dW = 1/2 sum_k (tau x d_k) . dd_k,   Q = 1/2 sum_k D_k^T (tau x D_k q)
//
// (for directors: Q = (0, tau x d1, tau x d2, tau x d3)/2, docs/theory.md,
// "Rigid bodies in directors"). Q is linear in q: dQ/dq = 1/2 sum_k D_k^T [tau]x D_k,
// dQ/dv = 0. Over a step its discrete work is dq . Q(qm, tm), booked as
// supplied in the energy account (Force's default work_kind).
//
// A particle has no orientation: a torque on it is refused.

#include <array>

#include "hamilton/force.hpp"
#include "time_function.hpp"

namespace hamilton {

class AppliedTorque final : public Force {
 public:
  /// Throws ModelError for a body without extent (a particle) or with more
  /// than 12 coordinates. The torque in N m.
  AppliedTorque(std::string name, const Body& body, TimeFunction3 torque);

  std::string_view type() const override { return "torque"; }
  /// tau(t) in N m.
  Vector3 torque(double t) const { return value_at(tau_, t); }

  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;

 private:
  using DirectionMap = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 12>;
  std::array<DirectionMap, 3> D_;  ///< d_k = D_k q
  TimeFunction3 tau_;
};

}  // namespace hamilton
