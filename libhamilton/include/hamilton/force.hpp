#pragma once
// Non-conservative effects: a generalized force Q(q, v, t) (dampers, applied
// loads). The step equations evaluate it at the step midpoint, so its discrete
// work over a step is (q2 - q1) . Q(qm, vm, tm).

#include "hamilton/element.hpp"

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
};

}  // namespace hamilton
