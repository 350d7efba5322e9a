#pragma once
// Linear viscous drag on a body point: force -c dx/dt at x = B q, so the
// generalized force is Q = -c B^T B v. Non-conservative: over a step it does
// the discrete work (q2 - q1) . Q(vm) = -c h |B vm|^2 <= 0.

#include "hamilton/force.hpp"

namespace hamilton {

class ViscousDrag final : public Force {
 public:
  /// coefficient c in N s/m, >= 0.
  ViscousDrag(std::string name, const Body& body, const Vector3& point_B, double coefficient);

  std::string_view type() const override { return "viscous_drag"; }
  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;
  /// Its work (never positive) is dissipated, in the energy account.
  WorkKind work_kind() const override { return WorkKind::Dissipation; }

 private:
  Matrix BtB_;  ///< B^T B
  double c_;
};

}  // namespace hamilton
