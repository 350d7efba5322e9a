#include "small_dense_lu.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace hamilton {

SmallDenseLU::SmallDenseLU(int size)
    : n_(size),
      lu_(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0),
      transpositions_(static_cast<std::size_t>(size), 0) {}

namespace {

// The kernels, for a size known at compile time (N > 0: the loops unroll)
// or at run time (N = 0: size n).
template <int N>
void factorize_kernel(int n, double* __restrict a, int* __restrict transpositions) {
  if constexpr (N > 0) n = N;
  for (int k = 0; k < n; ++k) {
    double* col_k = a + k * n;
    int p = k;
    double biggest = std::abs(col_k[k]);
    for (int i = k + 1; i < n; ++i)
      if (std::abs(col_k[i]) > biggest) {  // the first largest, as Eigen's maxCoeff
        biggest = std::abs(col_k[i]);
        p = i;
      }
    transpositions[k] = p;
    if (biggest != 0.0) {
      if (p != k)
        for (int j = 0; j < n; ++j) std::swap(a[k + j * n], a[p + j * n]);
      const double pivot = col_k[k];
      for (int i = k + 1; i < n; ++i) col_k[i] /= pivot;
    }
    for (int j = k + 1; j < n; ++j) {
      double* col_j = a + j * n;
      const double u = col_j[k];
      for (int i = k + 1; i < n; ++i) col_j[i] -= col_k[i] * u;
    }
  }
}

template <int N>
void solve_kernel(int n, const double* __restrict a, const int* __restrict transpositions,
                  double* __restrict x) {
  if constexpr (N > 0) n = N;
  for (int k = 0; k < n; ++k) std::swap(x[k], x[transpositions[k]]);
  // Column by column, skipping zeros, as Eigen's triangular solve within a panel.
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    if (xj == 0.0) continue;
    const double* col = a + j * n;
    for (int i = j + 1; i < n; ++i) x[i] -= xj * col[i];
  }
  for (int j = n - 1; j >= 0; --j) {
    if (x[j] == 0.0) continue;
    const double* col = a + j * n;
    x[j] /= col[j];
    const double xj = x[j];
    for (int i = 0; i < j; ++i) x[i] -= xj * col[i];
  }
}

}  // namespace

void SmallDenseLU::factorize() {
  with_unrolled_size(n_,
                     [&](auto N) { factorize_kernel<N>(n_, lu_.data(), transpositions_.data()); });
}

double SmallDenseLU::pivot_ratio() const {
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < n_; ++k) {
    const double d = std::abs(lu_[static_cast<std::size_t>(k * n_ + k)]);
    lo = k == 0 ? d : std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

void SmallDenseLU::solve_in_place(double* x) const {
  with_unrolled_size(n_,
                     [&](auto N) { solve_kernel<N>(n_, lu_.data(), transpositions_.data(), x); });
}

}  // namespace hamilton
