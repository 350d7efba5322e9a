#pragma once
// Sparse LU of the Newton matrix by SuiteSparse KLU (internal header: KLU
// stays out of libhamilton's public headers).
//
// The pattern never changes, so the symbolic analysis (BTF + COLAMD ordering)
// is done once; the first numeric factorization chooses the pivots and
// allocates; later ones refactorize with the same pivot sequence, which
// allocates nothing. When the pivots have gone bad for the new values (the
// reciprocal pivot growth or condition estimate drops), a full factorization
// with fresh pivoting is done instead.

#include <klu.h>

#include "hamilton/jacobian_matrix.hpp"

namespace hamilton {

class KluFactorization {
 public:
  // A compressed column matrix of `size`, whose pattern stays fixed.
  KluFactorization(int size, const int* col_starts, const int* row_indices);
  ~KluFactorization();
  KluFactorization(const KluFactorization&) = delete;
  KluFactorization& operator=(const KluFactorization&) = delete;

  FactorStatus factorize(const double* values);
  // x = A^-1 b with the last factorization.
  void solve(const VectorView& b, VectorOut x);

 private:
  int size_;
  const int* col_starts_;
  const int* row_indices_;
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
};

}  // namespace hamilton
