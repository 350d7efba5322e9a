#pragma once
// The baselines' sparse Newton matrices with SUNDIALS (internal to
// libhamilton/schemes): a SparseAssembly's matrix as a SUNDIALS
// compressed-column matrix, and SUNDIALS' KLU solver (sunlinsol_klu) on it.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "sparse_derivatives.hpp"

namespace hamilton {

// A new CSC SUNMatrix with the assembly's pattern (square); throws on failure.
SUNMatrix make_sparse_matrix(const SparseAssembly& assembly, SUNContext context);
// Copies the assembly's pattern and values into `matrix`, made by make_sparse_matrix.
void copy_to_sparse_matrix(const SparseAssembly& assembly, SUNMatrix matrix);

// KLU on a fixed pattern, called directly (not through a package): the
// symbolic analysis at the first factorization, refactorization after.
class SundialsKlu {
 public:
  SundialsKlu(const SparseAssembly& pattern, SUNContext context);
  ~SundialsKlu();
  SundialsKlu(const SundialsKlu&) = delete;
  SundialsKlu& operator=(const SundialsKlu&) = delete;
  // 0 on success, KLU's flag otherwise (a singular matrix is > 0).
  int factorize(const SparseAssembly& values);
  // x = A^-1 b (size entries each); 0 on success.
  int solve(const double* b, double* x);

 private:
  void release();
  SUNMatrix matrix_ = nullptr;
  N_Vector b_ = nullptr, x_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
};

}  // namespace hamilton
