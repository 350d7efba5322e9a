#pragma once
// A general algebraic surface F(x) = 0 given as a sum of monomials about a
// centre p, for point-on-surface joints beyond the quadrics and the torus:
//
//   F(x) = sum_t c_t y_x^(i_t) y_y^(j_t) y_z^(k_t),   y = x - p,
//
// with exact gradient and Hessian. A polynomial of total degree <= 2 is a
// quadric (is_quadratic(): the midpoint gradient is exact); a higher one is
// handled by the point-on-surface joint's Gonzalez discrete gradient, so the
// end-point scheme keeps the energy exactly for any such surface (as for the
// torus). `length` is the length over which F's curvature changes (the
// Gonzalez small-step switch, surface.hpp).
//
// Choice: a closed set of algebraic terms rather than an expression parser,
// so that a model file can state any polynomial surface (a superellipsoid
// x^4 + y^4 + z^4 = 1, a Clebsch-like cubic, a quartic bowl) with exact
// derivatives and no code generation. Any other smooth F is a C++ Surface
// subclass (value, gradient, Hessian, is_quadratic, length_scale).

#include <array>
#include <vector>

#include "surface.hpp"

namespace hamilton {

class PolynomialSurface final : public Surface {
 public:
  struct Term {
    double coefficient = 0.0;
    std::array<int, 3> powers{0, 0, 0};  ///< of y_x, y_y, y_z; each in [0, kMaxPower]
  };
  static constexpr int kMaxPower = 12;

  /// Throws ModelError for no terms, a coefficient that is not finite, a power
  /// outside [0, kMaxPower], all terms constant, or a length that is not > 0.
  PolynomialSurface(std::vector<Term> terms, const Vector3& centre, double length);

  std::string describe() const override;
  double value(const Vector3& x) const override;
  Vector3 gradient(const Vector3& x) const override;
  Matrix3 hessian(const Vector3& x) const override;
  bool is_quadratic() const override { return degree_ <= 2; }
  double length_scale() const override { return length_; }
  int degree() const { return degree_; }

 private:
  std::vector<Term> terms_;
  Vector3 centre_;
  double length_;
  int degree_ = 0;
};

}  // namespace hamilton
