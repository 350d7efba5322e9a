#pragma once
// A linear point-to-point damper: a force along the line of the two points,
// proportional to the rate of change of their distance,
//
//   f_A = -c (dl/dt) n = -c (d . u) / (d . d) d,   f_B = -f_A,
//   d = x_A - x_B = C q + d0,  u = dd/dt = C v,  n = d / l,
//
// with c >= 0 in N s/m; the generalized force is Q = C^T f_A. Over a step the
// scheme evaluates it at (qm, vm) with C dq = h u_m, so its discrete work is
// dq . Q = -c h (d_m . u_m)^2 / |d_m|^2 <= 0: a damper only removes energy.
// At zero length the direction is undefined and the damper exerts no force.

#include "hamilton/force.hpp"
#include "point_pair.hpp"

namespace hamilton {

class LinearDamper final : public Force {
 public:
  /// Throws ModelError unless damping is finite and >= 0 (N s/m).
  LinearDamper(std::string name, PointPair ends, double damping);

  std::string_view type() const override { return "damper"; }
  const PointPair& ends() const { return ends_; }
  double damping() const { return c_; }

  void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const override;
  void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                 MatrixOut dQ_dv) const override;
  /// Its work (never positive) is dissipated, in the energy account.
  WorkKind work_kind() const override { return WorkKind::Dissipation; }

 private:
  PointPair ends_;
  double c_;
};

}  // namespace hamilton
