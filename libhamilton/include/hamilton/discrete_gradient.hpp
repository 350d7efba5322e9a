#pragma once
// The Gonzalez discrete gradient of a scalar function that is not quadratic
// (docs/theory.md, step equations; O. Gonzalez, "Time integration and discrete
// Hamiltonian systems", J. Nonlinear Sci. 6, 1996).
//
// For f: R^n -> R with gradient g and Hessian H, and two points q1, q2,
// dq = q2 - q1, qm = (q1 + q2)/2:
//
//   dG(q1, q2) = g(qm) + r dq,    r = (f(q2) - f(q1) - g(qm) . dq) / |dq|^2.
//
// It satisfies the discrete-gradient identity dG . dq = f(q2) - f(q1) for any
// dq (the correction r dq adds exactly the part the midpoint gradient misses),
// is symmetric in (q1, q2), and tends to g(qm) as dq -> 0 (the midpoint rule
// is exact up to O(|dq|^3), so r = O(|dq|)). Potentials and constraints that
// are at most quadratic do not need it: g(qm) alone is exact for them.
//
// Its derivative with respect to q2 (what the Newton matrix of a step needs):
//
//   d dG / d q2 = H(qm)/2 + r I + dq w^T,
//   w = (g(q2) - g(qm) - H(qm) dq / 2 - 2 r dq) / |dq|^2,
//
// from dr/dq2 = w (differentiate the numerator, g(q2) - g(qm) - H(qm) dq/2,
// and the denominator, 2 dq). Not symmetric in general.
//
// Small steps: the numerator is computed by cancellation, with a round-off
// of about eps times the size of f's terms; divided by |dq|^2 it would swamp
// r, and w even more, when dq is tiny. So below |dq| = cbrt(eps) L, with L
// the length over which f varies (a torus: its tube radius), the functions
// return the midpoint gradient g(qm) and its derivative H(qm)/2 instead:
// there the midpoint rule's error in the identity, O(|f'''| |dq|^3), is
// itself at round-off level, and above it the noise of r dq is at most
// O(eps^(2/3)) relative to |g|. L is the caller's: a scale taken from |q|
// would make the switch depend on where the origin is.
//
// The functions combine values the caller has evaluated (f at both ends, g
// and H at the midpoint, g at q2): no callbacks and no allocation. The views
// accept fixed-size Eigen vectors and matrices (Vector3, Matrix3) without a
// copy.

#include "hamilton/types.hpp"

namespace hamilton {

/// True when |q2 - q1| <= cbrt(eps) length: the midpoint gradient is used.
bool gonzalez_uses_midpoint(const VectorView& q1, const VectorView& q2, double length);

/// dG(q1, q2) into dG (size n). f1 = f(q1), f2 = f(q2), grad_m = g(qm);
/// length: L above, in the units of q.
void gonzalez_discrete_gradient(const VectorView& q1, const VectorView& q2, double length,
                                double f1, double f2, const VectorView& grad_m, VectorOut dG);

/// d dG / d q2 into J (n x n). grad_2 = g(q2); hess_m = H(qm), symmetric.
void gonzalez_discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                           double length, double f1, double f2,
                                           const VectorView& grad_m, const VectorView& grad_2,
                                           const MatrixView& hess_m, MatrixOut J);

}  // namespace hamilton
