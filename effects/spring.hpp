#pragma once
// A linear point-to-point spring: V = k/2 (l - L0)^2, l = |d|, d = x_A - x_B
// (point_pair.hpp), stiffness k >= 0 in N/m, rest length L0 >= 0 in m.
//
// V is not quadratic in q (l is a square root), so the midpoint gradient is
// not exact. The discrete gradient is the invariant-based one (Gonzalez;
// Betsch & Steinmann): with the quadratic invariant c = |d|^2 and V = W(c),
//
//   dV(q1, q2) = [(W(c2) - W(c1)) / (c2 - c1)] dc/dq(qm),  dc/dq(qm) = C^T (d1 + d2),
//
// exact because dc/dq(qm) . dq = (d1 + d2) . (d2 - d1) = c2 - c1. For this W
// the secant slope has a closed form without cancellation or a 0/0 limit:
//
//   s = (W(c2) - W(c1)) / (c2 - c1) = k/2 (1 - 2 L0 / (l1 + l2))
//
// ((l2 - L0)^2 - (l1 - L0)^2 = (l2 - l1)(l2 + l1 - 2 L0), c2 - c1 = (l2 - l1)(l2 + l1)),
// which tends to W'(c) = k/2 (1 - L0/l) as l2 -> l1. The force on A is -s (d1 + d2), on
// B its opposite, along the mean separation: so the discrete linear and
// angular momenta are conserved exactly, like the continuous ones.
//
// At zero length with L0 > 0 the force direction is undefined; the spring
// then exerts no force (no NaN), as it does when l1 + l2 = 0.

#include "hamilton/potential.hpp"
#include "point_pair.hpp"

namespace hamilton {

class LinearSpring final : public Potential {
 public:
  /// Throws ModelError unless stiffness and rest_length are finite and >= 0.
  LinearSpring(std::string name, PointPair ends, double stiffness, double rest_length);

  std::string_view type() const override { return "spring"; }
  const PointPair& ends() const { return ends_; }
  double stiffness() const { return k_; }
  double rest_length() const { return L0_; }
  /// l(q) = |x_A - x_B|, m.
  double length(const VectorView& q) const { return ends_.separation(q).norm(); }

  double energy(const VectorView& q) const override;
  void gradient(const VectorView& q, VectorOut dV) const override;
  void hessian(const VectorView& q, MatrixOut H) const override;
  /// Quadratic only with L0 = 0 (V = k/2 |d|^2); the discrete gradient below is
  /// used either way (for L0 = 0 it is the midpoint gradient).
  bool is_quadratic() const override { return L0_ == 0.0; }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, VectorOut dV) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                    MatrixOut H) const override;

 private:
  PointPair ends_;
  double k_;
  double L0_;
};

}  // namespace hamilton
