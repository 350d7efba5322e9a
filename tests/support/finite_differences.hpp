#pragma once
// Finite-difference checks shared by the Jacobian tests.

#include <algorithm>
#include <random>

#include "hamilton/types.hpp"

namespace hamilton::testing {

// Central differences of f: R^n -> R^m at x, step eps.
template <class F>
Matrix numeric_jacobian(F f, const Vector& x, Index m, double eps = 1e-6) {
  Matrix J(m, x.size());
  for (Index j = 0; j < x.size(); ++j) {
    Vector xp = x, xm = x;
    xp[j] += eps;
    xm[j] -= eps;
    J.col(j) = (f(xp) - f(xm)) / (2 * eps);
  }
  return J;
}

// |a - b| / max(1, |b|) in the Frobenius norm.
inline double relative_error(const Matrix& a, const Matrix& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// Uniform in [-scale, scale]^n.
inline Vector random_vector(std::mt19937& rng, Index n, double scale = 1.0) {
  std::uniform_real_distribution<double> d(-scale, scale);
  Vector v(n);
  for (Index i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

// Relative error of a scheme's assembled step Jacobian at unknowns y against
// central differences of its residual: scheme.step_equations(start, h, y, R, J*).
template <class Scheme, class Start>
double step_jacobian_error(Scheme& scheme, const Start& start, double h, const Vector& y,
                           double eps) {
  Vector R;
  Matrix J;
  scheme.step_equations(start, h, y, R, &J);
  auto residual = [&](const Vector& x) {
    Vector r;
    scheme.step_equations(start, h, x, r, nullptr);
    return r;
  };
  return relative_error(J, numeric_jacobian(residual, y, y.size(), eps));
}

}  // namespace hamilton::testing
