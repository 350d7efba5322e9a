#include "hamilton/jacobian_matrix.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "block_factorization.hpp"
#include "klu_factorization.hpp"
#include "small_dense_lu.hpp"

namespace hamilton {

namespace {

// The power of two nearest 1 / x (1 for x = 0): scaling by it is exact.
// 2^-e for x = m 2^e, m in [0.5, 1) (frexp's e), read off the exponent bits:
// frexp and ldexp were 3% of a double-pendulum step.
double inverse_power_of_two(double x) {
  if (!(x > 0.0)) return 1.0;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const int result = 2045 - biased;  // biased exponent of 2^-(biased - 1022)
  if (biased == 0 || biased == 0x7ff || result < 1 || result > 2046) {
    int e = 0;  // subnormal, infinite or out of range: the slow, exact way
    std::frexp(x, &e);
    return std::ldexp(1.0, -e);
  }
  return std::bit_cast<double>(static_cast<std::uint64_t>(result) << 52);
}

}  // namespace

Storage choose_storage(LinearSolver solver, int size, int dense_limit) {
  switch (solver) {
    case LinearSolver::Dense: return Storage::Dense;
    case LinearSolver::Klu: return Storage::Sparse;
    case LinearSolver::Block: return Storage::Block;
    case LinearSolver::Auto: break;
  }
  if (size <= dense_limit) return Storage::Dense;
  return size >= kDefaultBlockMinimum ? Storage::Block : Storage::Sparse;
}

const char* to_string(Storage storage) {
  switch (storage) {
    case Storage::Dense: return "dense LU";
    case Storage::Sparse: return "sparse LU";
    case Storage::Block: return "block LU";
    case Storage::Structured: return "structured";
  }
  return "?";
}

JacobianMatrix::JacobianMatrix(int size, const std::vector<std::pair<int, int>>& entries,
                               Storage storage, const std::vector<int>& block_of)
    : size_(size), storage_(storage) {
  if (storage_ == Storage::Dense) {
    dense_ = Matrix::Zero(size, size);
    if (size <= kSmallDenseLuLimit)
      small_lu_ = std::make_unique<SmallDenseLU>(size);
    else
      dense_lu_ = Eigen::PartialPivLU<Matrix>(size);
    row_scale_ = Vector::Ones(size);
    col_scale_ = Vector::Ones(size);
    scaled_b_ = Vector::Zero(size);
    values_ = dense_.data();
    return;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size() + static_cast<std::size_t>(size));
  for (auto [r, c] : entries) triplets.emplace_back(r, c, 0.0);
  // The diagonal is always in the pattern: the saddle-point zero block gets an
  // explicit zero, which keeps the pattern independent of values.
  for (int i = 0; i < size; ++i) triplets.emplace_back(i, i, 0.0);
  sparse_.resize(size, size);
  sparse_.setFromTriplets(triplets.begin(), triplets.end());
  sparse_.makeCompressed();
  values_ = sparse_.valuePtr();
  row_scale_ = Vector::Ones(size);
  col_scale_ = Vector::Ones(size);
  scaled_b_ = Vector::Zero(size);
  scaled_values_ = Vector::Zero(sparse_.nonZeros());
  sparse_lu_ =
      std::make_unique<KluFactorization>(size, sparse_.outerIndexPtr(), sparse_.innerIndexPtr());
  if (storage_ == Storage::Block)
    block_lu_ = std::make_unique<BlockFactorization>(size, sparse_.outerIndexPtr(),
                                                     sparse_.innerIndexPtr(), block_of, entries);
}

JacobianMatrix::JacobianMatrix(int size, StructuredMatrix& structured)
    : size_(size), storage_(Storage::Structured), structured_(&structured) {}

JacobianMatrix::~JacobianMatrix() = default;

long JacobianMatrix::stored_entries() const {
  if (structured_) return 0;
  return storage_ == Storage::Dense ? long(size_) * long(size_) : long(sparse_.nonZeros());
}

int JacobianMatrix::slot(int row, int col) const {
  if (structured_) throw std::logic_error("JacobianMatrix: a structured matrix has no slots");
  if (storage_ == Storage::Dense) return col * size_ + row;
  const int* outer = sparse_.outerIndexPtr();
  const int* inner = sparse_.innerIndexPtr();
  const int* begin = inner + outer[col];
  const int* end = inner + outer[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw std::logic_error("JacobianMatrix: entry not in pattern");
  return static_cast<int>(it - inner);
}

void JacobianMatrix::set_zero() {
  if (structured_) return;  // its owner fills it whole
  const Index count = storage_ == Storage::Dense ? dense_.size() : sparse_.nonZeros();
  std::fill(values_, values_ + count, 0.0);
}

void JacobianMatrix::set_refinement(bool on) {
  if (block_lu_) block_lu_->set_refinement(on);
}

FactorStatus JacobianMatrix::factorize() {
  const FactorStatus status = factorize_values(nullptr);
  factorized_ = status == FactorStatus::Ok;
  return status;
}

FactorStatus JacobianMatrix::factorize_and_solve(const VectorView& b, VectorOut x) {
  const FactorStatus status = factorize_values(&b);
  factorized_ = status == FactorStatus::Ok;
  if (!factorized_) return status;
  if (block_holds_) {  // forward substitution done: scaled_b_ holds R b
    block_lu_->finish_solve(scaled_b_, x);
    x.array() *= col_scale_.array();
  } else {
    solve(b, x);
  }
  return status;
}

// b: also start the solve of J x = b (block path only; see factorize_and_solve).
FactorStatus JacobianMatrix::factorize_values(const VectorView* b) {
  if (structured_) {
    const FactorStatus status = structured_->factorize();
    pivot_ratio_ = structured_->pivot_ratio();
    return status;
  }
  if (storage_ == Storage::Dense) return factorize_dense();
  const Eigen::Map<const Vector> v(sparse_.valuePtr(), sparse_.nonZeros());
  // The same equilibration as the dense path, on the compressed columns;
  // the finiteness check rides on the first pass (one pass fewer over values).
  const int* outer = sparse_.outerIndexPtr();
  const int* inner = sparse_.innerIndexPtr();
  row_scale_.setZero();
  bool finite = true;
  for (int k = 0; k < outer[size_]; ++k) {
    const double a = std::abs(v[k]);
    finite &= a <= std::numeric_limits<double>::max();  // false for inf and NaN
    row_scale_[inner[k]] = std::max(row_scale_[inner[k]], a);
  }
  if (!finite) return FactorStatus::NonFinite;
  for (Index i = 0; i < size_; ++i) row_scale_[i] = inverse_power_of_two(row_scale_[i]);
  // KLU storage scales its copy of the values in this pass; the block path
  // scales as it fills its blocks and makes the copy only for a fallback.
  for (int j = 0; j < size_; ++j) {
    double m = 0.0;
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      m = std::max(m, std::abs(row_scale_[inner[k]] * v[k]));
    col_scale_[j] = inverse_power_of_two(m);
    if (!block_lu_) scale_column(j);
  }
  block_holds_ = false;
  if (block_lu_) {  // scales each block as it fills it: no scaled copy
    if (b) scaled_b_ = row_scale_.cwiseProduct(*b);
    const FactorStatus status = block_lu_->factorize(v.data(), row_scale_.data(), col_scale_.data(),
                                                     b ? scaled_b_.data() : nullptr);
    pivot_ratio_ = block_lu_->pivot_ratio();
    if (status == FactorStatus::Ok) {
      block_holds_ = true;
      return status;
    }
    ++block_fallbacks_;  // full sparse pivoting: never less robust than KLU alone
  }
  if (block_lu_)
    for (int j = 0; j < size_; ++j) scale_column(j);
  return sparse_lu_->factorize(scaled_values_.data());
}

namespace {

// Powers of two for the rows of a (column-major, n x n), then for the columns
// of the row-scaled matrix; false if a holds an inf or a NaN (checked in the
// first pass). Raw, unaliased arrays: at the dense path's sizes Eigen's
// run-time-sized expressions cost several times the arithmetic.
// N > 0: n == N, known at compile time (with_unrolled_size).
template <int N>
bool equilibrate(int n, const double* __restrict a, double* __restrict row_scale,
                 double* __restrict col_scale) {
  if constexpr (N > 0) n = N;
  bool finite = true;
  for (int i = 0; i < n; ++i) row_scale[i] = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = std::abs(a[i + j * n]);
      finite &= x <= std::numeric_limits<double>::max();  // false for inf and NaN
      row_scale[i] = std::max(row_scale[i], x);
    }
  if (!finite) return false;
  for (int i = 0; i < n; ++i) row_scale[i] = inverse_power_of_two(row_scale[i]);
  for (int j = 0; j < n; ++j) {
    double m = 0.0;
    for (int i = 0; i < n; ++i) m = std::max(m, std::abs(row_scale[i] * a[i + j * n]));
    col_scale[j] = inverse_power_of_two(m);
  }
  return true;
}

// scaled = diag(row_scale) a diag(col_scale), column-major n x n.
template <int N>
void scale_into(int n, const double* __restrict a, const double* __restrict row_scale,
                const double* __restrict col_scale, double* __restrict scaled) {
  if constexpr (N > 0) n = N;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) scaled[i + j * n] = row_scale[i] * a[i + j * n] * col_scale[j];
}

}  // namespace

FactorStatus JacobianMatrix::factorize_dense() {
  const int n = size_;
  const double* a = dense_.data();
  double* r = row_scale_.data();
  double* c = col_scale_.data();
  if (!with_unrolled_size(n, [&](auto N) { return equilibrate<N>(n, a, r, c); }))
    return FactorStatus::NonFinite;
  if (small_lu_) {
    with_unrolled_size(n, [&](auto N) { scale_into<N>(n, a, r, c, small_lu_->data()); });
    small_lu_->factorize();
    pivot_ratio_ = small_lu_->pivot_ratio();
  } else {
    dense_lu_.compute(row_scale_.asDiagonal() * dense_ * col_scale_.asDiagonal());
    const auto d = dense_lu_.matrixLU().diagonal().cwiseAbs();
    const double max_pivot = d.maxCoeff();
    pivot_ratio_ = max_pivot > 0.0 ? d.minCoeff() / max_pivot : 0.0;
  }
  // Below this the solution has no correct digits left.
  return pivot_ratio_ < 1e-15 ? FactorStatus::Singular : FactorStatus::Ok;
}

void JacobianMatrix::scale_column(int j) {
  const int* outer = sparse_.outerIndexPtr();
  const int* inner = sparse_.innerIndexPtr();
  const double* v = sparse_.valuePtr();
  for (int k = outer[j]; k < outer[j + 1]; ++k)
    scaled_values_[k] = row_scale_[inner[k]] * v[k] * col_scale_[j];
}

void JacobianMatrix::solve(const VectorView& b, VectorOut x) {
  if (structured_) return structured_->solve(b, x);
  // J^-1 b = C (R J C)^-1 R b
  if (small_lu_) {  // the same steps on raw arrays (Eigen's set-up outweighs them here)
    double* sb = scaled_b_.data();
    const double* r = row_scale_.data();
    const double* c = col_scale_.data();
    with_unrolled_size(size_, [&](auto N) {
      const int n = N > 0 ? int(N) : size_;
      for (int i = 0; i < n; ++i) sb[i] = r[i] * b[i];
      small_lu_->solve_in_place(sb);
      for (int i = 0; i < n; ++i) x[i] = sb[i] * c[i];
    });
    return;
  }
  scaled_b_ = row_scale_.cwiseProduct(b);
  if (storage_ == Storage::Dense)
    x.noalias() = dense_lu_.solve(scaled_b_);
  else if (block_holds_)
    block_lu_->solve(scaled_b_, x);
  else
    sparse_lu_->solve(scaled_b_, x);
  x.array() *= col_scale_.array();
}

Matrix JacobianMatrix::to_dense() const {
  if (structured_) {
    Matrix J(size_, size_);
    Vector e = Vector::Zero(size_);
    for (int j = 0; j < size_; ++j) {
      e[j] = 1.0;
      structured_->multiply(e, J.col(j));
      e[j] = 0.0;
    }
    return J;
  }
  if (storage_ == Storage::Dense) return dense_;
  return Matrix(sparse_);
}

void BlockSlots::add(double* values, const MatrixView& block, double scale) const {
  for (const Entry& e : entries) values[e.slot] += scale * block(e.i, e.j);
}

void BlockSlots::add_transposed(double* values, const MatrixView& block, double scale) const {
  for (const Entry& e : entries) values[e.slot] += scale * block(e.j, e.i);
}

namespace {

// Calls f(i, j, r, c) for every allowed entry of the block.
template <class F>
void for_each_entry(const std::vector<int>& rows, const std::vector<int>& cols,
                    const BlockMask& mask, F&& f) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) {
      if (rows[i] < 0 || cols[j] < 0) continue;
      if (!mask.empty() && !mask[i * cols.size() + j]) continue;
      f(static_cast<int>(i), static_cast<int>(j), rows[i], cols[j]);
    }
}

}  // namespace

void add_block_pattern(std::vector<std::pair<int, int>>& entries, const std::vector<int>& rows,
                       const std::vector<int>& cols, const BlockMask& mask) {
  for_each_entry(rows, cols, mask, [&](int, int, int r, int c) { entries.emplace_back(r, c); });
}

BlockSlots make_block_slots(const JacobianMatrix& J, const std::vector<int>& rows,
                            const std::vector<int>& cols, const BlockMask& mask) {
  BlockSlots b;
  for_each_entry(rows, cols, mask, [&](int i, int j, int r, int c) {
    b.entries.push_back({i, j, J.slot(r, c)});
  });
  return b;
}

std::vector<int> index_range(int first, int count) {
  std::vector<int> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) v[static_cast<std::size_t>(i)] = first + i;
  return v;
}

}  // namespace hamilton
