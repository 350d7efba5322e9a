#include "hamilton/potential.hpp"

namespace hamilton {

void Potential::discrete_gradient(const VectorView& q1, const VectorView& q2, VectorOut dV) const {
  // Exact for quadratic V: V(q2) - V(q1) = dV((q1 + q2) / 2) . (q2 - q1).
  gradient(0.5 * (q1 + q2), dV);
}

void Potential::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                             MatrixOut H) const {
  hessian(0.5 * (q1 + q2), H);
  H *= 0.5;
}

}  // namespace hamilton
