#pragma once
// The Newton matrix of a step, with its factorization.
//
// The sparsity pattern is fixed when the matrix is built (components declare
// their blocks once), so every entry has a fixed "slot" in a flat value
// array: components scatter into values()[slot] each iteration, and the same
// code fills the dense and the sparse storage. Dense LU (partial pivoting)
// serves small systems (unblocked, small_dense_lu.hpp, up to 32 unknowns;
// Eigen's PartialPivLU above); sparse LU (SuiteSparse KLU) with the symbolic
// analysis done once, and refactorization that reuses its memory, serves
// large ones. The block path (block_factorization.hpp) eliminates the
// model's own blocks (bodies, joints) in a tree-following order with dense
// kernels, and falls back to KLU for a factorization whose block pivots are
// not trusted.

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <memory>
#include <utility>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

enum class Storage { Dense, Sparse, Block, Structured };

/// Systems with at most this many unknowns use the dense path by default:
/// dense LU is level with KLU only for particle models; from one rigid link
/// on, KLU wins (docs/performance.md, "Dense against sparse").
inline constexpr int kDefaultDenseLimit = 10;
/// From this many unknowns on the block factorization serves by default:
/// below it, a tree of full-inertia links (the UR5) keeps sparsity inside its
/// blocks that KLU uses and a dense block LU gives up (docs/performance.md,
/// "The block factorization").
inline constexpr int kDefaultBlockMinimum = 200;

/// The factorization a user may force (NewtonOptions::linear_solver, YAML
/// `newton: {linear_solver: auto|dense|klu|block}`); Auto chooses by size.
enum class LinearSolver { Auto, Dense, Klu, Block };
/// The storage for a system of `size` unknowns. Auto: dense LU up to
/// dense_limit, the block factorization from kDefaultBlockMinimum on, KLU
/// between (docs/performance.md).
Storage choose_storage(LinearSolver solver, int size, int dense_limit);
const char* to_string(Storage storage);

enum class FactorStatus { Ok, Singular, NonFinite };

/// A Newton matrix that keeps its own structure and factorization (the
/// reduced step's matrix along a tree, tree_recursion.hpp): the problem
/// fills it in NewtonProblem::evaluate(), not through value slots.
class StructuredMatrix {
 public:
  virtual ~StructuredMatrix() = default;
  virtual FactorStatus factorize() = 0;
  /// x = J^-1 b with the last factorization.
  virtual void solve(const VectorView& b, VectorOut x) = 0;
  /// y = J x (tests, diagnostics).
  virtual void multiply(const VectorView& x, VectorOut y) const = 0;
  /// As JacobianMatrix::pivot_ratio().
  virtual double pivot_ratio() const = 0;
};

/// The Newton matrix: fixed pattern, flat value slots, dense LU, KLU or block LU.
class JacobianMatrix {
 public:
  /// entries: the (row, column) pairs that may be non-zero; duplicates allowed.
  /// block_of (Storage::Block only): the block of each unknown.
  JacobianMatrix(int size, const std::vector<std::pair<int, int>>& entries, Storage storage,
                 const std::vector<int>& block_of = {});
  /// Storage::Structured: `structured` (which must outlive it) holds the
  /// values and factorizes them; values() is null and set_zero() does nothing.
  JacobianMatrix(int size, StructuredMatrix& structured);
  ~JacobianMatrix();
  JacobianMatrix(const JacobianMatrix&) = delete;
  JacobianMatrix& operator=(const JacobianMatrix&) = delete;

  /// Unknowns (rows = columns).
  int size() const { return size_; }
  /// Which factorization serves it.
  Storage storage() const { return storage_; }
  /// Entries held: the pattern plus the diagonal (sparse), size^2 (dense).
  long stored_entries() const;
  /// Position of (row, col) in values(); the entry must be in the pattern.
  int slot(int row, int col) const;
  /// The value slots components add into.
  double* values() { return values_; }
  /// Zeroes every value slot.
  void set_zero();

  /// Factorizes the current values (equilibrated); Ok, Singular or NonFinite.
  FactorStatus factorize();
  /// x = J^-1 b with the last factorization; x and b may not alias.
  void solve(const VectorView& b, VectorOut x);
  /// factorize(), then x = J^-1 b (x untouched unless Ok). The same x as the
  /// two calls; the block path does the forward substitution inside the
  /// factorization's sweep, which on a long chain saves a pass over blocks
  /// that no longer fit in cache.
  FactorStatus factorize_and_solve(const VectorView& b, VectorOut x);
  /// Block storage refines an ill-conditioned solve once against the matrix
  /// (on by default). A caller that iterates on its true residual anyway
  /// (Newton's next iteration is a refinement step) may turn it off: on a
  /// slender-link chain it ran on every solve, a second pass over all blocks.
  void set_refinement(bool on);
  /// A successful factorization is held (solve() may be called).
  bool factorized() const { return factorized_; }
  /// Ratio of smallest to largest pivot magnitude of the last dense
  /// factorization, of the equilibrated matrix (1 for sparse; the block
  /// pivots' ratio for block storage).
  double pivot_ratio() const { return pivot_ratio_; }
  /// Block storage: factorizations handed to KLU because the block pivots
  /// were not trusted (since construction).
  long block_fallbacks() const { return block_fallbacks_; }

  /// The matrix as a dense copy (tests, diagnostics).
  Matrix to_dense() const;

 private:
  FactorStatus factorize_values(const VectorView* b);
  FactorStatus factorize_dense();
  /// scaled_values_ of column j: row_scale_ J col_scale_ (sparse storage).
  void scale_column(int j);
  int size_;
  Storage storage_;
  double* values_ = nullptr;
  Matrix dense_;
  Eigen::PartialPivLU<Matrix> dense_lu_;          ///< dense above kSmallDenseLuLimit
  std::unique_ptr<class SmallDenseLU> small_lu_;  ///< dense up to kSmallDenseLuLimit
  /// Both paths factorize diag(row_scale_) J diag(col_scale_): powers of two
  /// that bring every row and column to magnitude about 1, so the pivot test
  /// does not depend on the model's units (mass 1e6 kg with lengths 1e3 m).
  Vector row_scale_, col_scale_, scaled_b_;
  Eigen::SparseMatrix<double> sparse_;
  Vector scaled_values_;  ///< sparse: the equilibrated values handed to KLU
  std::unique_ptr<class KluFactorization> sparse_lu_;
  std::unique_ptr<class BlockFactorization> block_lu_;
  StructuredMatrix* structured_ = nullptr;
  bool block_holds_ = false;  ///< the last factorization is the block one
  long block_fallbacks_ = 0;
  double pivot_ratio_ = 1.0;
  bool factorized_ = false;
};

/// Where a component's dense local block goes in the matrix: the block
/// entries (i, j) the matrix holds, each with its slot. Entries not listed are
/// never added: those of a dropped redundant row, and structural zeros
/// (structural_pattern.hpp).
struct BlockSlots {
  /// Block entry (i, j) goes to values()[slot].
  struct Entry {
    int i, j, slot;
  };
  std::vector<Entry> entries;  ///< the entries the matrix holds
  /// values[slot] += scale * block(i, j) for each entry.
  void add(double* values, const MatrixView& block, double scale) const;
  /// values[slot] += scale * block(j, i): the transposed block.
  void add_transposed(double* values, const MatrixView& block, double scale) const;
};

/// A mask marks, row-major over rows x cols, the entries that may be non-zero;
/// an empty mask marks all.
using BlockMask = std::vector<bool>;

/// The pattern of a block: (r, c) for every row in `rows` and column in `cols`
/// (global indices; -1 marks a dropped row or column, left out) the mask allows.
void add_block_pattern(std::vector<std::pair<int, int>>& entries, const std::vector<int>& rows,
                       const std::vector<int>& cols, const BlockMask& mask = {});
/// The slots of that block in J.
BlockSlots make_block_slots(const JacobianMatrix& J, const std::vector<int>& rows,
                            const std::vector<int>& cols, const BlockMask& mask = {});
/// first, first + 1, ..., first + count - 1.
std::vector<int> index_range(int first, int count);

}  // namespace hamilton
