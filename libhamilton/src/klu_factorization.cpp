#include "klu_factorization.hpp"

#include <stdexcept>

namespace hamilton {

namespace {
// Below this reciprocal condition estimate the reused pivots are not trusted.
constexpr double kRefactorRcond = 1e-12;
}  // namespace

KluFactorization::KluFactorization(int size, const int* col_starts, const int* row_indices)
    : size_(size), col_starts_(col_starts), row_indices_(row_indices) {
  klu_defaults(&common_);
  // COLAMD, not AMD: AMD orders A + A^T assuming diagonal pivots, which the
  // saddle point's zero block cannot give; the off-diagonal pivots then made
  // the fill of a chain superlinear (291 MB at N = 1000, against 12 MB at
  // N = 100). A column ordering bounds the fill whatever the row pivots.
  common_.ordering = 1;
  // No scaling of its own: JacobianMatrix hands KLU a matrix already
  // equilibrated by powers of two; KLU's row scaling pass was 5% of the
  // double pendulum's step (perf, docs/performance.md). -1, not 0: with 0
  // klu_refactor still walks the matrix to validate its pattern (another 5%);
  // the pattern is ours and fixed, and the values are checked finite first.
  common_.scale = -1;
  symbolic_ =
      klu_analyze(size, const_cast<int*>(col_starts), const_cast<int*>(row_indices), &common_);
  if (!symbolic_) throw std::runtime_error("KLU: symbolic analysis failed");
}

KluFactorization::~KluFactorization() {
  if (numeric_) klu_free_numeric(&numeric_, &common_);
  if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
}

FactorStatus KluFactorization::factorize(const double* values) {
  int* Ap = const_cast<int*>(col_starts_);
  int* Ai = const_cast<int*>(row_indices_);
  double* Ax = const_cast<double*>(values);
  if (numeric_) {
    // Same pivot sequence: no allocation. Check that it still fits.
    if (klu_refactor(Ap, Ai, Ax, symbolic_, numeric_, &common_) &&
        klu_rcond(symbolic_, numeric_, &common_) && common_.rcond > kRefactorRcond)
      return FactorStatus::Ok;
    klu_free_numeric(&numeric_, &common_);
  }
  numeric_ = klu_factor(Ap, Ai, Ax, symbolic_, &common_);
  if (!numeric_) return FactorStatus::Singular;
  if (!klu_rcond(symbolic_, numeric_, &common_) || !(common_.rcond > 1e-15))
    return FactorStatus::Singular;
  return FactorStatus::Ok;
}

void KluFactorization::solve(const VectorView& b, VectorOut x) {
  x = b;
  klu_solve(symbolic_, numeric_, size_, 1, x.data(), &common_);
}

}  // namespace hamilton
