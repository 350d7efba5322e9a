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
  /// Y += (a dQ/dq + b dQ/dv) X for X of local_size() rows, without forming
  /// the two matrices: the reduced step's dense path needs the Jacobians
  /// only times its tangent, and a force whose Jacobians are rank-one terms
  /// and bilinear maps (a joint damper) forms that product from its
  /// gradients in a fraction of the square matrices' work. Returns false
  /// where a force does not provide it (the default, Y untouched): the
  /// caller forms jacobians() then.
  virtual bool add_jacobians_times(const VectorView& q, const VectorView& v, double t, double a,
                                   double b, const MatrixView& X, MatrixOut Y) const {
    (void)q, (void)v, (void)t, (void)a, (void)b, (void)X, (void)Y;
    return false;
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
