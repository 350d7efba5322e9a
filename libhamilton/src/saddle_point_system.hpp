#pragma once
// The constrained least-change systems of set-up and diagnostics (internal):
//
//   [ M  G^T ] [x]   [f]
//   [ G   0  ] [y] = [b]
//
// with M the bodies' constant mass blocks and G(q, t) the constraint
// Jacobian. Its solution x is the M-orthogonal, minimum-norm correction
// M^-1 G^T (G M^-1 G^T)^-1 b for f = 0 (consistent initial conditions, the
// velocity projection of the metrics) and the index-1 accelerations with
// multipliers -y for f the applied force and b the acceleration bias.
// It is stored like the step's Newton matrix (jacobian_matrix.hpp): pattern
// declared once from the bodies' blocks and the joints' dofs, dense LU for
// small systems, KLU above and the block factorization for large ones, so
// that it costs O(n) per factorization for a chain instead of the O(n^3) of
// a dense pseudo-inverse.
//
// Rows left out (`active_rows[r]` false, e.g. redundant loop rows) get y_r = 0.
// Extra constraints (rows held only while the state is made consistent, e.g.
// a joint coordinate at a target, or the unilateral rows an impact holds)
// follow the system's rows, held unless set_held() releases one: a released
// row keeps its place in the pattern with the equation y_r = 0, so the
// active set of the impact law changes without a new structure.

#include <memory>
#include <vector>

#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

class SaddlePointSystem {
 public:
  // Empty active_rows: every row active. `extra` (dofs assigned) must
  // outlive this object.
  SaddlePointSystem(const System& system, const std::vector<bool>& active_rows,
                    const std::vector<const Constraint*>& extra = {},
                    int dense_limit = kDefaultDenseLimit);
  ~SaddlePointSystem();
  SaddlePointSystem(const SaddlePointSystem&) = delete;
  SaddlePointSystem& operator=(const SaddlePointSystem&) = delete;

  // Evaluates G(q, t), which the functions below use.
  void set_configuration(const VectorView& q, double t);
  // Holds (the default) or releases an extra constraint's row (row >= the
  // system's constraint_count()) from the next factorize() on.
  void set_held(int row, bool held) { held_[static_cast<std::size_t>(row)] = held ? 1 : 0; }
  // Assembles the matrix with the last G and factorizes it.
  FactorStatus factorize();
  // Solves with the last factorization: f has one entry per coordinate, b
  // one per constraint row of the system, then of the extra constraints
  // (rows left out are ignored).
  void solve(const VectorView& f, const VectorView& b, VectorOut x, VectorOut y);

  // Rows: the system's, then the extra constraints'.
  int rows() const { return m_; }
  // G v (the rows left out included).
  void jacobian_times(const VectorView& v, VectorOut out) const;
  // The columns `cols` of G, dense (rows x cols.size()).
  void jacobian_columns(const std::vector<int>& cols, MatrixOut out) const;
  // max over rows of sum_k |G_rk q_k|: the size of the terms of g, against
  // which its residual is judged.
  double term_scale(const VectorView& q) const;

  Storage storage() const { return J_->storage(); }

 private:
  struct ConstraintBlock {
    const Constraint* c;
    int first_row;
    Vector q;
    Matrix G;
    BlockSlots G_slots, GT_slots;
    Matrix G_held = {};  // G with the released rows zeroed (extra constraints only)
  };
  const System& system_;
  int n_, m_;
  std::vector<int> y_row_;          // position in the unknowns of each constraint row, -1: left out
  std::vector<char> held_;          // per row: 0 for a released extra row
  std::vector<int> diagonal_slot_;  // per row: the (y_r, y_r) slot of an extra row, -1 otherwise
  std::unique_ptr<JacobianMatrix> J_;
  std::vector<BlockSlots> body_slots_;
  std::vector<ConstraintBlock> constraints_;
  Vector rhs_, solution_;
};

}  // namespace hamilton
