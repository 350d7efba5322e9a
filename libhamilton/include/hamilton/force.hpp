#pragma once
// Non-conservative effects: a generalized force Q(q, v, t) (dampers, applied
// loads). The step equations evaluate it at the step midpoint, so its discrete
// work over a step is (q2 - q1) . Q(qm, vm, tm): step_work(), which the
// energy account (energy_account.hpp) books by work_kind().

#include "hamilton/element.hpp"
#include "hamilton/energy_account.hpp"

namespace hamilton {

/// A non-conservative effect: a generalized force Q(q, v, t).
class Force : public Element {
 public:
  using Element::Element;

  /// Q (N per m of coordinate: N for point coordinates, N m for directors),
  /// local_size() values; q local, v its rates, t in s.
  virtual void evaluate(const VectorView& q, const VectorView& v, double t, VectorOut Q) const = 0;
  /// dQ/dq and dQ/dv, local_size() square each.
  virtual void jacobians(const VectorView& q, const VectorView& v, double t, MatrixOut dQ_dq,
                         MatrixOut dQ_dv) const = 0;
  /// Whether add_jacobians_times() is its own product, without the two
  /// square matrices (a joint damper's, whose Jacobians are rank-one terms
  /// and bilinear maps): the reduced step's dense path, which needs the
  /// Jacobians only times its tangent, asks first and forms jacobians()
  /// for a force without it.
  virtual bool has_jacobians_times() const { return false; }
  /// Y += (a dQ/dq + b dQ/dv) X for X of local_size() rows. By default from
  /// jacobians() (two local_size() squares, allocated): the step calls it
  /// only where has_jacobians_times().
  virtual void add_jacobians_times(const VectorView& q, const VectorView& v, double t, double a,
                                   double b, const MatrixView& X, MatrixOut Y) const {
    Matrix dQ_dq(local_size(), local_size()), dQ_dv(local_size(), local_size());
    jacobians(q, v, t, dQ_dq, dQ_dv);
    Y.noalias() += (a * dQ_dq + b * dQ_dv) * X;
  }
  /// evaluate() and add_jacobians_times() at one (q, v, t), for a force
  /// whose two share their work (a joint damper's coordinate expansion).
  virtual void evaluate_with_jacobians_times(const VectorView& q, const VectorView& v, double t,
                                             VectorOut Q, double a, double b, const MatrixView& X,
                                             MatrixOut Y) const {
    evaluate(q, v, t, Q);
    add_jacobians_times(q, v, t, a, b, X, Y);
  }

  /// Its work over a step as the step equations apply it (J; docs/theory.md,
  /// energy accounts): dq . Q(qm, vm, tm), qm the step's midpoint, vm = dq / h,
  /// tm its mid-time. A force that entered the step otherwise overrides it.
  /// `Q` is scratch of local_size() values.
  virtual double step_work(const VectorView& dq, const VectorView& qm, const VectorView& vm,
                           double tm, VectorOut Q) const {
    evaluate(qm, vm, tm, Q);
    return dq.dot(Q);
  }
  /// How its work is booked: Supply (a load, the default: work of either
  /// sign) or Dissipation (dampers, drag, friction: never positive).
  virtual WorkKind work_kind() const { return WorkKind::Supply; }
};

}  // namespace hamilton
