#pragma once
// Conservative effects: a potential V(q) and its discrete gradient.
//
// discrete_gradient(q1, q2) must satisfy (q2 - q1) . dV = V(q2) - V(q1)
// exactly (Gonzalez); for a potential at most quadratic in q the midpoint
// gradient does, and that is the default.

#include "hamilton/element.hpp"

namespace hamilton {

/// A conservative effect (gravity, a spring): its potential energy V(q).
class Potential : public Element {
 public:
  using Element::Element;

  /// V(q) in J, q local.
  virtual double energy(const VectorView& q) const = 0;
  /// dV/dq (J per coordinate unit), local_size() values.
  virtual void gradient(const VectorView& q, VectorOut dV) const = 0;
  /// d2V/dq2, local_size() square.
  virtual void hessian(const VectorView& q, MatrixOut H) const = 0;

  /// True when V is at most quadratic in q (the midpoint gradient is then exact).
  virtual bool is_quadratic() const = 0;
  /// dV with (q2 - q1) . dV = V(q2) - V(q1) exactly; the midpoint gradient by default.
  virtual void discrete_gradient(const VectorView& q1, const VectorView& q2, VectorOut dV) const;
  /// d/dq2 of discrete_gradient(q1, q2).
  virtual void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                            MatrixOut H) const;
  /// True when the Hessian is identically zero (uniform gravity): the scheme
  /// then adds no Jacobian block for it.
  virtual bool has_zero_hessian() const { return false; }
};

}  // namespace hamilton
