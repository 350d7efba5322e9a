#include "block_factorization.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace hamilton {

namespace {

// Below this pivot ratio the fixed block order is not trusted (the bound at
// which KLU stops reusing its pivot sequence, klu_factorization.cpp): the
// caller refactorizes with full sparse pivoting instead.
constexpr double kTrustedPivotRatio = 1e-12;
// Below this pivot ratio a solve is refined once against the matrix: block
// pivoting alone lost up to 1e-12 relative (the slider-crank's 1e-7 kg m^2
// crank) where dense LU keeps 1e-16.
constexpr double kRefinedPivotRatio = 1e-6;

using BlockMap = Eigen::Map<Matrix>;

// X = D^-1 X with D's in-place LU and its row interchanges.
template <class M>
void apply_inverse(const BlockMap& lu, const int* swaps, M&& x) {
  for (Index j = 0; j < lu.rows(); ++j)
    if (swaps[j] != j) x.row(j).swap(x.row(swaps[j]));
  lu.triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu.triangularView<Eigen::Upper>().solveInPlace(x);
}

}  // namespace

BlockFactorization::BlockFactorization(int size, const int* col_starts, const int* row_indices,
                                       const std::vector<int>& block_of,
                                       const std::vector<std::pair<int, int>>& structural)
    : col_starts_(col_starts), row_indices_(row_indices) {
  if (static_cast<int>(block_of.size()) != size)
    throw std::logic_error("BlockFactorization: one block per unknown expected");
  const int blocks = size == 0 ? 0 : 1 + *std::max_element(block_of.begin(), block_of.end());
  const auto ublocks = static_cast<std::size_t>(blocks);
  size_of_.assign(ublocks, 0);
  std::vector<int> local(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i)
    local[static_cast<std::size_t>(i)] = size_of_[static_cast<std::size_t>(block_of[i])]++;
  start_of_.assign(ublocks, 0);
  for (int b = 1; b < blocks; ++b)
    start_of_[static_cast<std::size_t>(b)] =
        start_of_[static_cast<std::size_t>(b - 1)] + size_of_[static_cast<std::size_t>(b - 1)];
  position_.resize(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i)
    position_[static_cast<std::size_t>(i)] =
        start_of_[static_cast<std::size_t>(block_of[i])] + local[static_cast<std::size_t>(i)];

  // The block graph, and each block's freedom: unknowns with a diagonal
  // entry (coordinates) less those without (multipliers): 6 for a rigid
  // body with its director rows, -5 for a revolute joint's rows.
  std::vector<std::set<int>> adjacent(ublocks);
  std::vector<char> has_diagonal(static_cast<std::size_t>(size), 0);
  for (auto [r, c] : structural) {
    const int br = block_of[static_cast<std::size_t>(r)];
    const int bc = block_of[static_cast<std::size_t>(c)];
    if (r == c) has_diagonal[static_cast<std::size_t>(r)] = 1;
    if (br != bc) {
      adjacent[static_cast<std::size_t>(br)].insert(bc);
      adjacent[static_cast<std::size_t>(bc)].insert(br);
    }
  }
  std::vector<int> freedom(ublocks, 0);
  for (int i = 0; i < size; ++i)
    freedom[static_cast<std::size_t>(block_of[static_cast<std::size_t>(i)])] +=
        has_diagonal[static_cast<std::size_t>(i)] ? 1 : -1;

  // Minimum degree among the blocks whose pivot is regular: a joint's rows
  // (zero diagonal) only once eliminated bodies have passed them at least as
  // much freedom as they have rows. A body eliminated into a single
  // neighbour passes it its freedom (a tree, leaves first: Baraff's order);
  // into several (a loop) the freedom goes to a pool those share, which the
  // first of them to be eliminated draws on. Otherwise the second joint on a
  // body would pivot on the one degree of freedom the first left it: zero.
  std::vector<int> pool_freedom;
  std::vector<std::vector<int>> pool_members;
  std::vector<std::vector<int>> pools_of(ublocks);
  auto available = [&](int b) {
    int f = freedom[static_cast<std::size_t>(b)];
    for (int p : pools_of[static_cast<std::size_t>(b)])
      f += pool_freedom[static_cast<std::size_t>(p)];
    return f;
  };
  std::set<std::pair<std::size_t, int>> ready;
  std::vector<char> queued(ublocks, 0), done(ublocks, 0);
  auto requeue = [&](int b, bool force) {
    const auto ub = static_cast<std::size_t>(b);
    if (queued[ub]) ready.erase({adjacent[ub].size(), b});
    queued[ub] = force || available(b) >= 0;
    if (queued[ub]) ready.insert({adjacent[ub].size(), b});
  };
  for (int b = 0; b < blocks; ++b) requeue(b, false);
  std::vector<int> order;
  std::vector<std::vector<int>> later(ublocks);
  while (static_cast<int>(order.size()) < blocks) {
    if (ready.empty())  // nothing provably regular: the pivot test will tell
      for (int b = 0; b < blocks; ++b)
        if (!done[static_cast<std::size_t>(b)]) requeue(b, true);
    const int k = ready.begin()->second;
    const auto uk = static_cast<std::size_t>(k);
    ready.erase(ready.begin());
    queued[uk] = 0;
    done[uk] = 1;
    order.push_back(k);
    later[uk].assign(adjacent[uk].begin(), adjacent[uk].end());
    // Draw the rows' freedom from the pools; pass on what is left.
    std::set<int> touched(later[uk].begin(), later[uk].end());
    int deficit = std::max(0, -freedom[uk]);
    for (int p : pools_of[uk]) {
      auto& f = pool_freedom[static_cast<std::size_t>(p)];
      const int take = std::min(f, deficit);
      f -= take;
      deficit -= take;
    }
    const int passed = std::max(0, freedom[uk]);
    for (int u : later[uk]) {
      auto& a = adjacent[static_cast<std::size_t>(u)];
      if (queued[static_cast<std::size_t>(u)]) ready.erase({a.size(), u});
      queued[static_cast<std::size_t>(u)] = 0;
      a.erase(k);
      for (int v : later[uk])
        if (v != u) a.insert(v);
    }
    if (later[uk].size() == 1) {
      freedom[static_cast<std::size_t>(later[uk].front())] += passed;
    } else if (later[uk].size() > 1 && passed > 0) {
      const int p = static_cast<int>(pool_freedom.size());
      pool_freedom.push_back(passed);
      pool_members.push_back(later[uk]);
      for (int u : later[uk]) pools_of[static_cast<std::size_t>(u)].push_back(p);
    }
    // Pools k drew on may no longer cover their other members.
    for (int p : pools_of[uk])
      for (int b : pool_members[static_cast<std::size_t>(p)])
        if (!done[static_cast<std::size_t>(b)]) touched.insert(b);
    for (int u : touched) requeue(u, false);
    pools_of[uk].clear();
    adjacent[uk].clear();
  }

  // Storage: the diagonal blocks, then (u, k) and (k, u) for every pivot k and
  // later neighbour u; these include every fill block.
  std::vector<int> diagonal(ublocks);
  std::unordered_map<long long, int> offset_of;
  int total = 0;
  for (int b = 0; b < blocks; ++b) {
    diagonal[static_cast<std::size_t>(b)] = total;
    total += size_of_[static_cast<std::size_t>(b)] * size_of_[static_cast<std::size_t>(b)];
  }
  auto key = [blocks](int i, int j) { return static_cast<long long>(i) * blocks + j; };
  for (int k : order)
    for (int u : later[static_cast<std::size_t>(k)]) {
      const int area =
          size_of_[static_cast<std::size_t>(k)] * size_of_[static_cast<std::size_t>(u)];
      offset_of[key(u, k)] = total;
      offset_of[key(k, u)] = total + area;
      total += 2 * area;
    }
  auto offset = [&](int i, int j) {
    return i == j ? diagonal[static_cast<std::size_t>(i)] : offset_of.at(key(i, j));
  };
  for (int k : order) {
    const auto& us = later[static_cast<std::size_t>(k)];
    Pivot p{k, diagonal[static_cast<std::size_t>(k)], static_cast<int>(couplings_.size()),
            0, static_cast<int>(updates_.size()),     0};
    for (int u : us) couplings_.push_back({u, offset(u, k), offset(k, u)});
    for (int u : us)
      for (int v : us)
        updates_.push_back({offset(u, v), offset(u, k), offset(k, v),
                            size_of_[static_cast<std::size_t>(u)],
                            size_of_[static_cast<std::size_t>(v)]});
    p.couplings_end = static_cast<int>(couplings_.size());
    p.updates_end = static_cast<int>(updates_.size());
    pivots_.push_back(p);
  }
  entries_ = col_starts[size];
  destination_.resize(static_cast<std::size_t>(entries_));
  for (int c = 0; c < size; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    for (int e = col_starts[c]; e < col_starts[c + 1]; ++e) {
      const auto ur = static_cast<std::size_t>(row_indices[e]);
      const int br = block_of[ur];
      destination_[static_cast<std::size_t>(e)] =
          offset(br, block_of[uc]) + local[ur] + local[uc] * size_of_[static_cast<std::size_t>(br)];
    }
  }
  store_.assign(static_cast<std::size_t>(total), 0.0);
  row_swaps_.assign(static_cast<std::size_t>(size), 0);
  work_ = Vector::Zero(size);
  residual_ = Vector::Zero(size);
  correction_ = Vector::Zero(size);
}

FactorStatus BlockFactorization::factorize(const double* values) {
  values_ = values;
  std::fill(store_.begin(), store_.end(), 0.0);
  double* s = store_.data();
  for (int e = 0; e < entries_; ++e) s[destination_[static_cast<std::size_t>(e)]] = values[e];
  double min_pivot = std::numeric_limits<double>::infinity();
  double max_pivot = 0.0;
  pivot_ratio_ = 0.0;
  for (const Pivot& p : pivots_) {
    const int n = size_of_[static_cast<std::size_t>(p.block)];
    BlockMap d(s + p.diagonal, n, n);
    int* swaps = row_swaps_.data() + start_of_[static_cast<std::size_t>(p.block)];
    // LU with partial pivoting inside the block.
    for (int j = 0; j < n; ++j) {
      Index row = 0;
      const double magnitude = d.col(j).tail(n - j).cwiseAbs().maxCoeff(&row);
      if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return FactorStatus::Singular;
      min_pivot = std::min(min_pivot, magnitude);
      max_pivot = std::max(max_pivot, magnitude);
      swaps[j] = j + static_cast<int>(row);
      if (row != 0) d.row(j).swap(d.row(swaps[j]));
      const int rest = n - j - 1;
      d.col(j).tail(rest) /= d(j, j);
      d.bottomRightCorner(rest, rest).noalias() -= d.col(j).tail(rest) * d.row(j).tail(rest);
    }
    for (int c = p.couplings_begin; c < p.couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      apply_inverse(d, swaps,
                    BlockMap(s + k.upper, n, size_of_[static_cast<std::size_t>(k.block)]));
    }
    for (int u = p.updates_begin; u < p.updates_end; ++u) {
      const Update& k = updates_[static_cast<std::size_t>(u)];
      BlockMap(s + k.target, k.rows, k.cols).noalias() -=
          BlockMap(s + k.lower, k.rows, n) * BlockMap(s + k.upper, n, k.cols);
    }
  }
  pivot_ratio_ = max_pivot > 0.0 ? min_pivot / max_pivot : 1.0;
  return pivot_ratio_ < kTrustedPivotRatio ? FactorStatus::Singular : FactorStatus::Ok;
}

void BlockFactorization::solve(const VectorView& b, VectorOut x) {
  substitute(b, x);
  if (pivot_ratio_ >= kRefinedPivotRatio) return;
  residual_ = b;
  const Index n = x.size();
  for (Index c = 0; c < n; ++c)
    for (int e = col_starts_[c]; e < col_starts_[c + 1]; ++e)
      residual_[row_indices_[e]] -= values_[e] * x[c];
  substitute(residual_, correction_);
  x += correction_;
}

void BlockFactorization::substitute(const VectorView& b, VectorOut x) {
  const Index size = static_cast<Index>(position_.size());
  for (Index i = 0; i < size; ++i) work_[position_[static_cast<std::size_t>(i)]] = b[i];
  double* s = store_.data();
  // Forward: z_k = D_k^-1 b_k, then b_u -= (u, k) z_k for the later blocks.
  for (const Pivot& p : pivots_) {
    const auto uk = static_cast<std::size_t>(p.block);
    const int n = size_of_[uk];
    auto z = work_.segment(start_of_[uk], n);
    apply_inverse(BlockMap(s + p.diagonal, n, n), row_swaps_.data() + start_of_[uk], z);
    for (int c = p.couplings_begin; c < p.couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      const auto uu = static_cast<std::size_t>(k.block);
      work_.segment(start_of_[uu], size_of_[uu]).noalias() -=
          BlockMap(s + k.lower, size_of_[uu], n) * z;
    }
  }
  // Backward: x_k = z_k - sum_u (D_k^-1 (k, u)) x_u.
  for (auto p = pivots_.rbegin(); p != pivots_.rend(); ++p) {
    const auto uk = static_cast<std::size_t>(p->block);
    const int n = size_of_[uk];
    auto z = work_.segment(start_of_[uk], n);
    for (int c = p->couplings_begin; c < p->couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      const auto uu = static_cast<std::size_t>(k.block);
      z.noalias() -=
          BlockMap(s + k.upper, n, size_of_[uu]) * work_.segment(start_of_[uu], size_of_[uu]);
    }
  }
  for (Index i = 0; i < size; ++i) x[i] = work_[position_[static_cast<std::size_t>(i)]];
}

}  // namespace hamilton
