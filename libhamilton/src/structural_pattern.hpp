#pragma once
// Which entries of the components' local blocks can be non-zero, found once
// per model, so that the Newton matrix (and the set-up's saddle-point
// matrix) holds only those (internal header).
//
// - A body's mass block is constant: its zeros are exact.
// - A quadratic constraint (Constraint::is_quadratic) has constant row
//   Hessians d2g_r: the union of their non-zeros is exact. Its Jacobian is
//   affine in q; an entry that vanishes at two random configurations is
//   taken as a structural zero (a coincidence has probability zero).
// - Everything else keeps its full block.
// Whatever the pattern, the step's residual is evaluated in full, so a
// missed entry could only slow Newton down, never change the converged step.

#include "hamilton/constraint.hpp"
#include "hamilton/jacobian_matrix.hpp"

namespace hamilton {

// True where m(i, j) != 0, row-major.
BlockMask nonzero_mask(const MatrixView& m);
// The mask of the transposed block (mask is rows x cols).
BlockMask transposed_mask(const BlockMask& mask, int rows, int cols);

struct ConstraintPattern {
  BlockMask G;  // rows x local_size(): G and the discrete gradient Gd
  BlockMask H;  // local_size() square: sum mu_r d2g_r and its discrete derivative
};
// Empty masks (all entries) unless the constraint is quadratic.
ConstraintPattern constraint_pattern(const Constraint& c);

}  // namespace hamilton
