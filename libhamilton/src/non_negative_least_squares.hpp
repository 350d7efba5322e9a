#pragma once
// Non-negative least squares: min |A x - b| subject to x >= 0, by the
// active-set method of Lawson and Hanson (Solving Least Squares Problems,
// 1974, ch. 23). The contact scheme uses it on a few columns (the contact
// forces of dependent rows on one body) to find a split of their forces in
// which no contact pulls (docs/theory.md, dependent contact rows).

#include "hamilton/types.hpp"

namespace hamilton {

/// x >= 0 minimizing |A x - b|, its support's columns independent (at most
/// rank A of them non-zero). `tolerance` is the gradient A^T (b - A x)
/// below which a zero x_j stays zero (Lawson-Hanson's dual feasibility).
Vector non_negative_least_squares(const Matrix& A, const Vector& b, double tolerance);

}  // namespace hamilton
