#pragma once
// Block LU of the Newton matrix following the model's structure (internal).
//
// The unknowns are grouped into blocks the model knows (unknown_blocks.hpp):
// a body's coordinates with its own rows (directors), and each other
// constraint's rows. Eliminating whole blocks in an order chosen on the
// block graph (minimum degree, so a tree is eliminated leaves first with no
// fill, the idea of Baraff 1996) turns the sparse LU into dense operations
// on 3..18-sized blocks, cheaper than KLU's bookkeeping from ~200 unknowns
// on (docs/performance.md). A joint's rows (zero diagonal of the saddle
// point) become eligible only once eliminated bodies have passed them as
// much freedom as they have rows.
//
// Pivoting is partial, inside each diagonal block only; the caller falls back
// to a fully pivoted sparse LU when the pivots say that was not enough.
// Everything is allocated by the constructor: factorize() and solve() do not
// allocate.

#include <utility>
#include <vector>

#include "hamilton/jacobian_matrix.hpp"

namespace hamilton {

class BlockFactorization {
 public:
  // A compressed column matrix of `size` (col_starts, row_indices, which must
  // outlive this object); block_of[i] is the block of unknown i;
  // `structural` the (row, col) pairs that may be non-zero (the explicit
  // zeros of the compressed pattern's diagonal left out).
  BlockFactorization(int size, const int* col_starts, const int* row_indices,
                     const std::vector<int>& block_of,
                     const std::vector<std::pair<int, int>>& structural);

  // Factorizes A = diag(row_scale) V diag(col_scale), V the matrix of
  // `values`, one per entry of the compressed pattern (kept, unchanged, until
  // the last solve: an ill-conditioned solve is refined once); a null scale
  // is all ones. Each block is scaled as it is filled, while in cache: a
  // scaled copy of the values was a write and a read more per entry.
  // Singular when a pivot ratio (smallest over largest pivot magnitude)
  // falls below the bound at which the fixed block order is not trusted.
  // With b (size unknowns), the forward substitution of b is done in the
  // same sweep, while each block is still in cache; finish_solve(b, x) then
  // completes x = A^-1 b.
  FactorStatus factorize(const double* values, const double* row_scale = nullptr,
                         const double* col_scale = nullptr, const double* b = nullptr);
  // x = A^-1 b with the last factorization; x and b may not alias.
  void solve(const VectorView& b, VectorOut x);
  // The rest of solve(b, x) after factorize(values, b) with the same b.
  void finish_solve(const VectorView& b, VectorOut x);
  // An ill-conditioned solve is refined once against the matrix (default);
  // a caller that iterates on its own true residual (Newton: each iteration
  // is a refinement step) turns that off and saves a pass over every block.
  void set_refinement(bool on) { refinement_ = on; }
  // Smallest over largest pivot magnitude over all blocks.
  double pivot_ratio() const { return pivot_ratio_; }
  int block_count() const { return static_cast<int>(size_of_.size()); }
  // Dense entries stored, fill included (against the pattern's for the tests).
  Index stored_entries() const { return static_cast<Index>(store_.size()); }
  // Blocks stored off the diagonal, fill blocks included.
  Index off_diagonal_blocks() const { return 2 * static_cast<Index>(couplings_.size()); }

 private:
  // Off the diagonal, a block is stored as its leading corner that can be
  // non-zero (the constructor's extents): (u, k) below the pivot k as
  // lower_rows x lower_cols, (k, u) above it with all of k's rows x upper_cols.
  struct Coupling {
    int block;  // a later-eliminated neighbour u of the pivot block k
    int lower;  // offset of block (u, k)
    int upper;  // offset of block (k, u)
    int lower_rows, lower_cols, upper_cols;
  };
  struct Update {
    int target;  // offset of block (u, v) -= (u, k) * (k, v)
    int lower, upper;
    int rows, depth, cols;  // the corner (u, k) is rows x depth, (k, v) used depth x cols
    int target_rows;        // stored rows of (u, v)
  };
  struct Pivot {
    int block;
    int diagonal;  // offset of block (k, k)
    int couplings_begin, couplings_end;
    int updates_begin, updates_end;
    int preparations_end;  // blocks to fill before this pivot (from the last pivot's end)
  };
  // A block zeroed and given its matrix entries (scatter_* up to entries_end).
  struct Preparation {
    int offset, area;
    int entries_end;
  };
  void substitute(const VectorView& b, VectorOut x);  // block forward and back substitution
  void load(const double* b);                         // work_ = b in block order
  void forward(const Pivot& p);                       // z_k = D_k^-1 b_k, then b_u -= (u, k) z_k
  void backward(VectorOut x);  // x_k = z_k - sum_u (D_k^-1 (k, u)) x_u, x from work_
  void refine(const VectorView& b, VectorOut x);  // once, when the pivot ratio asks for it
  const int* col_starts_;
  const int* row_indices_;
  const double* values_ = nullptr;
  const double* row_scale_ = nullptr;  // of the last factorize(), null for ones
  const double* col_scale_ = nullptr;
  std::vector<int> size_of_, start_of_;         // per block; start in the block-ordered vector
  std::vector<int> position_;                   // unknown -> position in the block-ordered vector
  std::vector<Preparation> preparations_;       // in the order the pivots need them
  std::vector<int> scatter_target_;             // offset in store_ of each entry ...
  std::vector<int> scatter_source_;             // ... its position in the values ...
  std::vector<int> scatter_row_, scatter_col_;  // ... and its row and column in block order
  std::vector<Pivot> pivots_;                   // in elimination order
  std::vector<Coupling> couplings_;
  std::vector<Update> updates_;
  std::vector<double> store_;   // every dense block, column-major
  std::vector<int> row_swaps_;  // per position: LU row interchange inside its block
  Vector work_, residual_, correction_;
  Vector row_scale_at_, col_scale_at_;  // the scales in block order
  double pivot_ratio_ = 1.0;
  bool refinement_ = true;
};

}  // namespace hamilton
