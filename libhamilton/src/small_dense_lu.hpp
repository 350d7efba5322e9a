#pragma once
// LU with partial pivoting of a small dense matrix, unblocked, in place
// (internal header of jacobian_matrix.cpp).
//
// The same algorithm as Eigen's PartialPivLU below its blocking bound (16):
// per column the first largest pivot, a row swap, the column divided by the
// pivot, a rank-1 update of the trailing block; the solve substitutes column
// by column (so up to 8 unknowns, where Eigen's solve is one panel, the
// solutions are Eigen's bit for bit). Eigen's run-time-sized path costs
// several times the arithmetic at these sizes (expression set-up, the
// permutation matrix and the L1 norm it forms, panelled triangular solves):
// on the bowl's 4x4 Newton matrix about 1800 instructions per
// factorization with its equilibration, and 560 per solve, against about
// 720 and 180 here.

#include <type_traits>
#include <vector>

namespace hamilton {

/// Dense systems up to this size take SmallDenseLU. Measured (callgrind, a
/// factorization and a solve of a random matrix, GCC -O3): 0.37x Eigen's
/// instructions at 4 unknowns, 0.76x at 16, 0.93x at 32, 1.09x at 48.
inline constexpr int kSmallDenseLuLimit = 32;

/// f(std::integral_constant<int, N>{}) with N = n for n in 2..8, the sizes of
/// particle models, where loops over a compile-time N unroll; N = 0 (size
/// known at run time only) for any other n.
template <class F>
decltype(auto) with_unrolled_size(int n, F&& f) {
  switch (n) {
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 4: return f(std::integral_constant<int, 4>{});
    case 5: return f(std::integral_constant<int, 5>{});
    case 6: return f(std::integral_constant<int, 6>{});
    case 7: return f(std::integral_constant<int, 7>{});
    case 8: return f(std::integral_constant<int, 8>{});
    default: return f(std::integral_constant<int, 0>{});
  }
}

class SmallDenseLU {
 public:
  explicit SmallDenseLU(int size);
  int size() const { return n_; }
  /// The matrix factorized in place: column-major, size x size; fill it, then factorize().
  double* data() { return lu_.data(); }
  /// Factorizes data() (L unit lower and U, row transpositions kept). An
  /// exactly zero pivot column is left as it is and gives a pivot ratio of 0.
  void factorize();
  /// Smallest over largest |U_kk| of the last factorization.
  double pivot_ratio() const;
  /// x = A^-1 x in place, with the last factorization.
  void solve_in_place(double* x) const;

 private:
  int n_;
  std::vector<double> lu_;
  std::vector<int> transpositions_;  // row k was swapped with row transpositions_[k]
};

}  // namespace hamilton
