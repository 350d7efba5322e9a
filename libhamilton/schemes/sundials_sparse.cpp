#include "sundials_sparse.hpp"

#include <algorithm>
#include <stdexcept>

namespace hamilton {

SUNMatrix make_sparse_matrix(const SparseAssembly& assembly, SUNContext context) {
  SUNMatrix matrix =
      SUNSparseMatrix(assembly.rows(), assembly.cols(), assembly.nonzeros(), CSC_MAT, context);
  if (!matrix) throw std::runtime_error("SUNDIALS: cannot allocate a sparse matrix");
  copy_to_sparse_matrix(assembly, matrix);
  return matrix;
}

void copy_to_sparse_matrix(const SparseAssembly& assembly, SUNMatrix matrix) {
  std::copy(assembly.col_starts().begin(), assembly.col_starts().end(), SM_INDEXPTRS_S(matrix));
  std::copy(assembly.row_indices().begin(), assembly.row_indices().end(), SM_INDEXVALS_S(matrix));
  std::copy(assembly.values().begin(), assembly.values().end(), SM_DATA_S(matrix));
}

SundialsKlu::SundialsKlu(const SparseAssembly& pattern, SUNContext context) {
  matrix_ = make_sparse_matrix(pattern, context);
  b_ = N_VNew_Serial(pattern.rows(), context);
  x_ = b_ ? N_VNew_Serial(pattern.rows(), context) : nullptr;
  solver_ = x_ ? SUNLinSol_KLU(x_, matrix_, context) : nullptr;
  if (!solver_ || SUNLinSolInitialize(solver_) != SUNLS_SUCCESS) {
    release();
    throw std::runtime_error("SUNDIALS: cannot create the KLU solver");
  }
}

SundialsKlu::~SundialsKlu() { release(); }

void SundialsKlu::release() {
  if (solver_) SUNLinSolFree(solver_);
  for (N_Vector v : {x_, b_})
    if (v) N_VDestroy(v);
  if (matrix_) SUNMatDestroy(matrix_);
  solver_ = nullptr;
  x_ = b_ = nullptr;
  matrix_ = nullptr;
}

int SundialsKlu::factorize(const SparseAssembly& values) {
  std::copy(values.values().begin(), values.values().end(), SM_DATA_S(matrix_));
  return SUNLinSolSetup(solver_, matrix_);
}

int SundialsKlu::solve(const double* b, double* x) {
  const auto n = N_VGetLength(b_);
  std::copy(b, b + n, N_VGetArrayPointer(b_));
  const int flag = SUNLinSolSolve(solver_, matrix_, x_, b_, 0.0);
  const double* xs = N_VGetArrayPointer(x_);
  std::copy(xs, xs + n, x);
  return flag;
}

}  // namespace hamilton
