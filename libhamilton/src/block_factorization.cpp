#include "block_factorization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace hamilton {

namespace {

// Below this pivot ratio inside one diagonal block the fixed block order is
// not trusted (the bound at which KLU stops reusing its pivot sequence,
// klu_factorization.cpp): the caller refactorizes with full sparse pivoting
// instead. Per block, not over the whole matrix: a slender link's axial
// inertia makes pivots of 1e-8 in its body block and, eliminated, of 1e7 in
// its joint's, a ratio of 1e-15 between blocks that is the model's, not
// a breakdown of the order.
constexpr double kTrustedPivotRatio = 1e-12;
// Below this ratio of the smallest to the largest pivot over all blocks a
// solve is refined once against the matrix: block pivoting alone lost up to
// 1e-12 relative (the slider-crank's 1e-7 kg m^2 crank, ratio 1e-8) where
// dense LU keeps 1e-16.
constexpr double kRefinedPivotRatio = 1e-6;

// Plain loops rather than Eigen's blocked kernels: at 5..23 rows their
// packing costs more than the arithmetic, and skipping zero multipliers
// keeps most of the sparsity inside the blocks (the mass blocks are
// kron(J, I3), a joint's rows touch few coordinates).

// x = D^-1 x for the `cols` columns of x (n rows each), with D's in-place LU
// (column-major, n x n) and its row interchanges.
void apply_inverse(const double* lu, int n, const int* swaps, double* x, int cols) {
  for (int c = 0; c < cols; ++c, x += n) {
    for (int j = 0; j < n; ++j)
      if (swaps[j] != j) std::swap(x[j], x[swaps[j]]);
    for (int j = 0; j < n; ++j) {
      const double xj = x[j];
      if (xj == 0.0) continue;
      const double* l = lu + j * n;
      for (int i = j + 1; i < n; ++i) x[i] -= l[i] * xj;
    }
    for (int j = n - 1; j >= 0; --j) {
      if (x[j] == 0.0) continue;
      const double* u = lu + j * n;
      const double xj = x[j] /= u[j];
      for (int i = 0; i < j; ++i) x[i] -= u[i] * xj;
    }
  }
}

// c -= a b with a (rows x depth), b (depth x cols), c (rows x cols), all
// column-major; b's and c's columns ldb and ldc apart.
void subtract_product(double* c, const double* a, const double* b, int rows, int depth, int cols,
                      int ldc, int ldb) {
  for (int k = 0; k < cols; ++k, c += ldc, b += ldb)
    for (int d = 0; d < depth; ++d) {
      const double f = b[d];
      if (f == 0.0) continue;
      const double* ad = a + d * rows;
      for (int r = 0; r < rows; ++r) c[r] -= ad[r] * f;
    }
}

// In-place LU with partial pivoting of the column-major n x n block d;
// false on a zero or non-finite pivot. Tracks the pivot magnitudes.
bool factor_block(double* d, int n, int* swaps, double& smallest, double& largest) {
  for (int j = 0; j < n; ++j) {
    double* dj = d + j * n;
    int row = j;
    for (int i = j + 1; i < n; ++i)
      if (std::abs(dj[i]) > std::abs(dj[row])) row = i;
    const double magnitude = std::abs(dj[row]);
    if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return false;
    smallest = std::min(smallest, magnitude);
    largest = std::max(largest, magnitude);
    swaps[j] = row;
    if (row != j)
      for (int c = 0; c < n; ++c) std::swap(d[c * n + j], d[c * n + row]);
    const double inverse = 1.0 / dj[j];
    for (int i = j + 1; i < n; ++i) dj[i] *= inverse;
    for (int c = j + 1; c < n; ++c) {
      double* dc = d + c * n;
      const double f = dc[j];
      if (f == 0.0) continue;
      for (int i = j + 1; i < n; ++i) dc[i] -= dj[i] * f;
    }
  }
  return true;
}

}  // namespace

BlockFactorization::BlockFactorization(int size, const int* col_starts, const int* row_indices,
                                       const std::vector<int>& block_of,
                                       const std::vector<std::pair<int, int>>& structural)
    : col_starts_(col_starts), row_indices_(row_indices) {
  if (static_cast<int>(block_of.size()) != size)
    throw std::logic_error("BlockFactorization: one block per unknown expected");
  // An unknown without a block (-1: a row the caller's map left out) would
  // index every per-block table out of range.
  for (int i = 0; i < size; ++i)
    if (block_of[static_cast<std::size_t>(i)] < 0)
      throw std::logic_error("BlockFactorization: unknown " + std::to_string(i) +
                             " has no block (block " +
                             std::to_string(block_of[static_cast<std::size_t>(i)]) + ")");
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

  // Extents: a block (u, k) off the diagonal is stored as its leading
  // rows x cols, the corner that can be non-zero. A body's unknowns are its
  // coordinates, then its director multipliers, and what couples it to
  // another block touches coordinates only: a joint's Hessian couples two
  // bodies' 12 coordinates, not the 18 x 18 of their blocks. Elimination
  // keeps the corners: L (u, k) U (k, v) fills (u, v) in rows(u, k) x
  // cols(k, v). Only a block (k, u) above the pivot k fills all its rows
  // (D_k^-1 (k, u)), so it is stored with all of k's. The skipped entries
  // are exact zeros: the results are those of the full blocks, bit for bit.
  std::vector<int> rank(ublocks);
  for (std::size_t r = 0; r < order.size(); ++r) rank[static_cast<std::size_t>(order[r])] = int(r);
  auto key = [blocks](int i, int j) { return static_cast<long long>(i) * blocks + j; };
  std::unordered_map<long long, std::pair<int, int>> extent;  // (i, j) -> rows, cols used
  auto widen = [&](int i, int j, int rows, int cols) {
    auto& e = extent[key(i, j)];
    e.first = std::max(e.first, rows);
    e.second = std::max(e.second, cols);
  };
  auto extent_of = [&](int i, int j) {  // none: a structurally zero block
    const auto it = extent.find(key(i, j));
    return it == extent.end() ? std::pair<int, int>{0, 0} : it->second;
  };
  for (int c = 0; c < size; ++c)
    for (int e = col_starts[c]; e < col_starts[c + 1]; ++e) {
      const auto ur = static_cast<std::size_t>(row_indices[e]);
      const auto uc = static_cast<std::size_t>(c);
      if (block_of[ur] != block_of[uc])
        widen(block_of[ur], block_of[uc], local[ur] + 1, local[uc] + 1);
    }
  for (int k : order) {
    const auto& us = later[static_cast<std::size_t>(k)];
    for (int u : us)
      for (int v : us)
        if (u != v) widen(u, v, extent_of(u, k).first, extent_of(k, v).second);
  }
  // Stored rows (the leading dimension) and columns of block (i, j).
  auto stored = [&](int i, int j) -> std::pair<int, int> {
    if (i == j)
      return {size_of_[static_cast<std::size_t>(i)], size_of_[static_cast<std::size_t>(i)]};
    const auto [rows, cols] = extent_of(i, j);
    const bool above = rank[static_cast<std::size_t>(i)] < rank[static_cast<std::size_t>(j)];
    return {above ? size_of_[static_cast<std::size_t>(i)] : rows, cols};
  };

  // Storage: for every pivot k in elimination order its diagonal block and
  // the blocks (u, k) of its later neighbours u, then the blocks (k, u) in
  // reverse elimination order (these include every fill block). The
  // factorization and the forward substitution stream forward through the
  // first part, the back substitution through the second: on a long chain the
  // blocks outgrow the caches, and laid out by block number they had been
  // interleaved streams, two of them backwards.
  std::vector<int> diagonal(ublocks);
  std::unordered_map<long long, int> offset_of;
  int total = 0;
  auto area = [&](int i, int j) {
    const auto [rows, cols] = stored(i, j);
    return rows * cols;
  };
  for (int k : order) {
    diagonal[static_cast<std::size_t>(k)] = total;
    total += area(k, k);
    for (int u : later[static_cast<std::size_t>(k)]) {
      offset_of[key(u, k)] = total;
      total += area(u, k);
    }
  }
  for (auto k = order.rbegin(); k != order.rend(); ++k)
    for (int u : later[static_cast<std::size_t>(*k)]) {
      offset_of[key(*k, u)] = total;
      total += area(*k, u);
    }
  auto offset = [&](int i, int j) {
    return i == j ? diagonal[static_cast<std::size_t>(i)] : offset_of.at(key(i, j));
  };
  std::vector<int> target_areas;  // per update
  for (int k : order) {
    const auto& us = later[static_cast<std::size_t>(k)];
    Pivot p{k, diagonal[static_cast<std::size_t>(k)], static_cast<int>(couplings_.size()),
            0, static_cast<int>(updates_.size()),     0,
            0};
    for (int u : us) {
      const auto [lower_rows, lower_cols] = stored(u, k);
      couplings_.push_back(
          {u, offset(u, k), offset(k, u), lower_rows, lower_cols, stored(k, u).second});
    }
    for (int u : us)
      for (int v : us) {
        const auto [rows, depth] = stored(u, k);
        updates_.push_back({offset(u, v), offset(u, k), offset(k, v), rows, depth,
                            stored(k, v).second, stored(u, v).first});
        target_areas.push_back(area(u, v));
      }
    p.couplings_end = static_cast<int>(couplings_.size());
    p.updates_end = static_cast<int>(updates_.size());
    pivots_.push_back(p);
  }
  // Each block is zeroed and receives its matrix entries just before the
  // first pivot that reads or updates it: one pass over the store per
  // factorization instead of a fill, a scatter and the elimination.
  struct Scatter {
    int target, source, row, col;  // row, col: positions in block order (for the scaling)
    bool operator<(const Scatter& o) const { return target < o.target; }
  };
  std::unordered_map<int, std::vector<Scatter>> entries_of;  // block offset -> its entries
  for (int c = 0; c < size; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    for (int e = col_starts[c]; e < col_starts[c + 1]; ++e) {
      const auto ur = static_cast<std::size_t>(row_indices[e]);
      const int br = block_of[ur];
      const int bc = block_of[uc];
      const int base = offset(br, bc);
      entries_of[base].push_back(
          {base + local[ur] + local[uc] * stored(br, bc).first, e, position_[ur], position_[uc]});
    }
  }
  std::vector<char> prepared(static_cast<std::size_t>(total) + 1, 0);  // by block base offset
  auto prepare = [&](int base, int block_area) {
    if (prepared[static_cast<std::size_t>(base)]) return;
    prepared[static_cast<std::size_t>(base)] = 1;
    auto& list = entries_of[base];
    std::sort(list.begin(), list.end());
    for (const Scatter& e : list) {
      scatter_target_.push_back(e.target);
      scatter_source_.push_back(e.source);
      scatter_row_.push_back(e.row);
      scatter_col_.push_back(e.col);
    }
    preparations_.push_back({base, block_area, static_cast<int>(scatter_target_.size())});
  };
  for (Pivot& p : pivots_) {
    prepare(p.diagonal, area(p.block, p.block));
    for (int c = p.couplings_begin; c < p.couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      prepare(k.lower, k.lower_rows * k.lower_cols);
      prepare(k.upper, size_of_[static_cast<std::size_t>(p.block)] * k.upper_cols);
    }
    for (int u = p.updates_begin; u < p.updates_end; ++u) {
      const Update& k = updates_[static_cast<std::size_t>(u)];
      prepare(k.target, target_areas[static_cast<std::size_t>(u)]);
    }
    p.preparations_end = static_cast<int>(preparations_.size());
  }
  store_.assign(static_cast<std::size_t>(total), 0.0);
  row_swaps_.assign(static_cast<std::size_t>(size), 0);
  work_ = Vector::Zero(size);
  residual_ = Vector::Zero(size);
  correction_ = Vector::Zero(size);
  row_scale_at_ = Vector::Ones(size);
  col_scale_at_ = Vector::Ones(size);
}

FactorStatus BlockFactorization::factorize(const double* values, const double* row_scale,
                                           const double* col_scale, const double* b) {
  values_ = values;
  row_scale_ = row_scale;
  col_scale_ = col_scale;
  const auto size = position_.size();
  for (std::size_t i = 0; i < size; ++i) {
    row_scale_at_[position_[i]] = row_scale ? row_scale[i] : 1.0;
    col_scale_at_[position_[i]] = col_scale ? col_scale[i] : 1.0;
  }
  const double* rs = row_scale_at_.data();
  const double* cs = col_scale_at_.data();
  double* s = store_.data();
  if (b) load(b);
  double min_pivot = std::numeric_limits<double>::infinity();
  double max_pivot = 0.0;
  pivot_ratio_ = 0.0;
  double worst_block_ratio = 1.0;
  int preparation = 0, entry = 0;
  for (const Pivot& p : pivots_) {
    for (; preparation < p.preparations_end; ++preparation) {
      const Preparation& block = preparations_[static_cast<std::size_t>(preparation)];
      std::fill(s + block.offset, s + block.offset + block.area, 0.0);
      // (r v) c, as a scaled copy of the values had been computed.
      for (; entry < block.entries_end; ++entry) {
        const auto ue = static_cast<std::size_t>(entry);
        s[scatter_target_[ue]] =
            (rs[scatter_row_[ue]] * values[scatter_source_[ue]]) * cs[scatter_col_[ue]];
      }
    }
    const int n = size_of_[static_cast<std::size_t>(p.block)];
    double* d = s + p.diagonal;
    int* swaps = row_swaps_.data() + start_of_[static_cast<std::size_t>(p.block)];
    double block_min = std::numeric_limits<double>::infinity(), block_max = 0.0;
    if (!factor_block(d, n, swaps, block_min, block_max)) return FactorStatus::Singular;
    if (n > 0) {
      worst_block_ratio = std::min(worst_block_ratio, block_min / block_max);
      min_pivot = std::min(min_pivot, block_min);
      max_pivot = std::max(max_pivot, block_max);
    }
    for (int c = p.couplings_begin; c < p.couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      apply_inverse(d, n, swaps, s + k.upper, k.upper_cols);
    }
    for (int u = p.updates_begin; u < p.updates_end; ++u) {
      const Update& k = updates_[static_cast<std::size_t>(u)];
      subtract_product(s + k.target, s + k.lower, s + k.upper, k.rows, k.depth, k.cols,
                       k.target_rows, n);
    }
    if (b) forward(p);
  }
  pivot_ratio_ = max_pivot > 0.0 ? min_pivot / max_pivot : 1.0;
  return worst_block_ratio < kTrustedPivotRatio ? FactorStatus::Singular : FactorStatus::Ok;
}

void BlockFactorization::solve(const VectorView& b, VectorOut x) {
  substitute(b, x);
  refine(b, x);
}

void BlockFactorization::finish_solve(const VectorView& b, VectorOut x) {
  backward(x);
  refine(b, x);
}

void BlockFactorization::refine(const VectorView& b, VectorOut x) {
  if (!refinement_ || pivot_ratio_ >= kRefinedPivotRatio) return;
  residual_ = b;
  const Index n = x.size();
  for (Index c = 0; c < n; ++c) {
    const double col = col_scale_ ? col_scale_[c] : 1.0;
    for (int e = col_starts_[c]; e < col_starts_[c + 1]; ++e) {
      const int r = row_indices_[e];
      residual_[r] -= ((row_scale_ ? row_scale_[r] : 1.0) * values_[e]) * col * x[c];
    }
  }
  substitute(residual_, correction_);
  x += correction_;
}

void BlockFactorization::substitute(const VectorView& b, VectorOut x) {
  load(b.data());
  for (const Pivot& p : pivots_) forward(p);
  backward(x);
}

void BlockFactorization::load(const double* b) {
  const auto size = position_.size();
  for (std::size_t i = 0; i < size; ++i) work_[position_[i]] = b[i];
}

void BlockFactorization::forward(const Pivot& p) {
  const double* s = store_.data();
  const auto uk = static_cast<std::size_t>(p.block);
  const int n = size_of_[uk];
  double* z = work_.data() + start_of_[uk];
  apply_inverse(s + p.diagonal, n, row_swaps_.data() + start_of_[uk], z, 1);
  for (int c = p.couplings_begin; c < p.couplings_end; ++c) {
    const Coupling& k = couplings_[static_cast<std::size_t>(c)];
    const auto uu = static_cast<std::size_t>(k.block);
    subtract_product(work_.data() + start_of_[uu], s + k.lower, z, k.lower_rows, k.lower_cols, 1, 0,
                     0);
  }
}

void BlockFactorization::backward(VectorOut x) {
  const Index size = static_cast<Index>(position_.size());
  double* s = store_.data();
  for (auto p = pivots_.rbegin(); p != pivots_.rend(); ++p) {
    const auto uk = static_cast<std::size_t>(p->block);
    const int n = size_of_[uk];
    double* z = work_.data() + start_of_[uk];
    for (int c = p->couplings_begin; c < p->couplings_end; ++c) {
      const Coupling& k = couplings_[static_cast<std::size_t>(c)];
      const auto uu = static_cast<std::size_t>(k.block);
      subtract_product(z, s + k.upper, work_.data() + start_of_[uu], n, k.upper_cols, 1, 0, 0);
    }
  }
  for (Index i = 0; i < size; ++i) x[i] = work_[position_[static_cast<std::size_t>(i)]];
}

}  // namespace hamilton
