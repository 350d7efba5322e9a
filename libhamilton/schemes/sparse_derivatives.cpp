#include "sparse_derivatives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"
#include "hamilton/force.hpp"
#include "hamilton/potential.hpp"

namespace hamilton {

void SparseAssembly::begin() {
  cursor_ = 0;
  std::fill(value_.begin(), value_.end(), 0.0);
  if (!fixed_) {
    entry_row_.clear();
    entry_col_.clear();
  }
}

void SparseAssembly::add(int row, int col, double value) {
  if (!fixed_) {
    entry_row_.push_back(row);
    entry_col_.push_back(col);
    entry_value_.push_back(value);
    return;
  }
  if (cursor_ >= entry_slot_.size() || entry_row_[cursor_] != row || entry_col_[cursor_] != col)
    throw std::logic_error("SparseAssembly: the entries changed between evaluations");
  entry_value_[cursor_] = value;
  value_[std::size_t(entry_slot_[cursor_++])] += value;
}

void SparseAssembly::finish() {
  if (fixed_) {
    if (cursor_ != entry_slot_.size())
      throw std::logic_error("SparseAssembly: the entries changed between evaluations");
    return;
  }
  // Sort the entries by (column, row); equal positions share one slot.
  std::vector<std::size_t> order(entry_row_.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return entry_col_[a] != entry_col_[b] ? entry_col_[a] < entry_col_[b]
                                          : entry_row_[a] < entry_row_[b];
  });
  entry_slot_.assign(order.size(), 0);
  col_start_.assign(std::size_t(cols_) + 1, 0);
  row_index_.clear();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t e = order[k];
    const bool same = k > 0 && entry_col_[order[k - 1]] == entry_col_[e] &&
                      entry_row_[order[k - 1]] == entry_row_[e];
    if (!same) {
      row_index_.push_back(entry_row_[e]);
      ++col_start_[std::size_t(entry_col_[e]) + 1];
    }
    entry_slot_[e] = int(row_index_.size()) - 1;
  }
  std::partial_sum(col_start_.begin(), col_start_.end(), col_start_.begin());
  value_.assign(row_index_.size(), 0.0);
  for (std::size_t e = 0; e < entry_slot_.size(); ++e)
    value_[std::size_t(entry_slot_[e])] += entry_value_[e];
  fixed_ = true;
}

void SparseAssembly::multiply_add(const VectorView& x, double scale, VectorOut out) const {
  for (std::size_t e = 0; e < entry_slot_.size(); ++e)
    out[entry_row_[e]] += scale * entry_value_[e] * x[entry_col_[e]];
}

namespace {

// Central-difference step for a coordinate of size x: about eps^(1/3) relative.
double difference_step(double x) {
  return std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x));
}

}  // namespace

ComponentDerivatives::ComponentDerivatives(const System& system)
    : system_(system), skip_(std::size_t(system.constraint_count()), 0) {
  auto make = [](int size, int rows) {
    Local b;
    b.q.resize(size);
    b.v.resize(size);
    b.a.resize(size);
    b.mu.resize(rows);
    b.out.resize(std::max(size, rows));
    b.out2.resize(std::max(size, rows));
    b.block.resize(std::max(size, rows), size);
    b.block2.resize(size, size);
    return b;
  };
  for (const auto& p : system.potentials())
    potentials_.push_back(make(p->has_zero_hessian() ? 0 : p->local_size(), 0));
  for (const auto& f : system.forces()) forces_.push_back(make(f->local_size(), 0));
  for (const auto& c : system.constraints())
    constraints_.push_back(make(c->local_size(), c->rows()));
}

void ComponentDerivatives::set_skipped_rows(const std::vector<int>& rows) {
  std::fill(skip_.begin(), skip_.end(), 0);
  for (const int r : rows) skip_[std::size_t(r)] = 1;
}

void ComponentDerivatives::mass(SparseAssembly& out, int row0, int col0, double scale) const {
  for (const auto& body : system_.bodies()) {
    const Matrix& M = body->mass_matrix();
    const int o = body->offset();
    for (int j = 0; j < M.cols(); ++j)
      for (int i = 0; i < M.rows(); ++i)
        if (M(i, j) != 0.0) out.add(row0 + o + i, col0 + o + j, scale * M(i, j));
  }
}

void ComponentDerivatives::applied_force(const VectorView& q, const VectorView& v, double t,
                                         SparseAssembly& out, int row0, int col_q, double scale_q,
                                         int col_v, double scale_v) {
  for (std::size_t i = 0; i < potentials_.size(); ++i) {
    const Potential& p = *system_.potentials()[i];
    // Gravity spans every body: its (zero) Hessian would fill the matrix.
    if (p.has_zero_hessian()) continue;
    Local& b = potentials_[i];
    const int L = p.local_size();
    gather(p, q, b.q);
    p.hessian(b.q, b.block2);
    const auto& d = p.dofs();
    for (int c = 0; c < L; ++c)
      for (int r = 0; r < L; ++r)
        out.add(row0 + d[std::size_t(r)], col_q + d[std::size_t(c)], -scale_q * b.block2(r, c));
  }
  for (std::size_t i = 0; i < forces_.size(); ++i) {
    const Force& f = *system_.forces()[i];
    Local& b = forces_[i];
    const int L = f.local_size();
    gather(f, q, b.q);
    gather(f, v, b.v);
    Matrix& dq = b.block2;
    b.block.resize(L, L);
    f.jacobians(b.q, b.v, t, dq, b.block);
    const auto& d = f.dofs();
    for (int c = 0; c < L; ++c)
      for (int r = 0; r < L; ++r) {
        out.add(row0 + d[std::size_t(r)], col_q + d[std::size_t(c)], scale_q * dq(r, c));
        out.add(row0 + d[std::size_t(r)], col_v + d[std::size_t(c)], scale_v * b.block(r, c));
      }
  }
}

// One constraint as every function over the constraints sees it: its
// buffers with q (and v, a where given) gathered, its rows, local size,
// first row, coordinates, and which of its rows are left out.
struct ComponentDerivatives::ConstraintAt {
  const Constraint& con;
  Local& b;
  int rows, L, r0;
  const std::vector<int>& dofs;
  const char* skip;  // per row of this constraint
  bool skipped(int r) const { return skip[r] != 0; }
  // G at the gathered q, in the buffers.
  Eigen::Block<Matrix> jacobian(double t) {
    auto G = b.block.topRows(rows);
    con.jacobian(b.q, t, G);
    return G;
  }
  // Adds d value/dx by central differences, x the local q or v buffer and
  // rows_at(value) the rows at the buffers' current values.
  template <class RowsAt>
  void add_differences(Vector& x, RowsAt&& rows_at, SparseAssembly& out, int row0, int col0,
                       double scale) {
    for (int c = 0; c < L; ++c) {
      const double x0 = x[c], h = difference_step(x0);
      x[c] = x0 + h;
      rows_at(b.out.head(rows));
      x[c] = x0 - h;
      rows_at(b.out2.head(rows));
      x[c] = x0;
      for (int r = 0; r < rows; ++r)
        if (!skipped(r))
          out.add(row0 + r0 + r, col0 + dofs[std::size_t(c)],
                  scale * (b.out[r] - b.out2[r]) / (2.0 * h));
    }
  }
};

template <class F>
void ComponentDerivatives::for_each_constraint(const VectorView& q, const VectorView* v,
                                               const VectorView* a, F&& visit) {
  for (std::size_t i = 0; i < constraints_.size(); ++i) {
    const Constraint& con = *system_.constraints()[i];
    Local& b = constraints_[i];
    gather(con, q, b.q);
    if (v) gather(con, *v, b.v);
    if (a) gather(con, *a, b.a);
    const int r0 = system_.row_offset(i);
    ConstraintAt c{con, b, con.rows(), con.local_size(), r0, con.dofs(), &skip_[std::size_t(r0)]};
    visit(c);
  }
}

void ComponentDerivatives::jacobian(const VectorView& q, double t, bool transposed,
                                    SparseAssembly& out, int row0, int col0, double scale) {
  for_each_constraint(q, nullptr, nullptr, [&](ConstraintAt& c) {
    const auto G = c.jacobian(t);
    for (int r = 0; r < c.rows; ++r) {
      if (c.skipped(r)) continue;
      for (int k = 0; k < c.L; ++k) {
        if (transposed)
          out.add(row0 + c.dofs[std::size_t(k)], col0 + c.r0 + r, scale * G(r, k));
        else
          out.add(row0 + c.r0 + r, col0 + c.dofs[std::size_t(k)], scale * G(r, k));
      }
    }
  });
}

void ComponentDerivatives::transpose_product_derivative(const VectorView& q, double t,
                                                        const VectorView& mu, SparseAssembly& out,
                                                        int row0, int col0, double scale) {
  for_each_constraint(q, nullptr, nullptr, [&](ConstraintAt& c) {
    Local& b = c.b;
    for (int r = 0; r < c.rows; ++r) b.mu[r] = c.skipped(r) ? 0.0 : mu[c.r0 + r];
    c.con.hessian_contract(b.q, t, b.mu, b.block2);
    for (int k = 0; k < c.L; ++k)
      for (int r = 0; r < c.L; ++r)
        out.add(row0 + c.dofs[std::size_t(r)], col0 + c.dofs[std::size_t(k)],
                scale * b.block2(r, k));
  });
}

void ComponentDerivatives::acceleration_rows_derivative(const VectorView& q, const VectorView& v,
                                                        const VectorView& a, double t,
                                                        SparseAssembly& out, int row0, int col_q,
                                                        double scale_q, int col_v, double scale_v) {
  for_each_constraint(q, &v, &a, [&](ConstraintAt& c) {
    Local& b = c.b;
    // bias(q, v) + G(q) a at the perturbed local coordinates, into `value`.
    auto rows_at = [&](VectorOut value) {
      c.con.acceleration_bias(b.q, b.v, t, value);
      value.noalias() += c.jacobian(t) * b.a;
    };
    c.add_differences(b.q, rows_at, out, row0, col_q, scale_q);
    c.add_differences(b.v, rows_at, out, row0, col_v, scale_v);
  });
}

void ComponentDerivatives::velocity_rows_derivative(const VectorView& q, const VectorView& v,
                                                    double t, SparseAssembly& out, int row0,
                                                    int col0, double scale) {
  for_each_constraint(q, &v, nullptr, [&](ConstraintAt& c) {
    Local& b = c.b;
    auto rows_at = [&](VectorOut value) {
      c.con.time_derivative(b.q, t, value);
      value.noalias() += c.jacobian(t) * b.v;
    };
    c.add_differences(b.q, rows_at, out, row0, col0, scale);
  });
}

void ComponentDerivatives::transpose_times(const VectorView& q, double t, const VectorView& x,
                                           VectorOut out_n) {
  for_each_constraint(q, nullptr, nullptr, [&](ConstraintAt& c) {
    Local& b = c.b;
    const auto G = c.jacobian(t);
    for (int r = 0; r < c.rows; ++r) b.mu[r] = c.skipped(r) ? 0.0 : x[c.r0 + r];
    b.out.head(c.L).noalias() = G.transpose() * b.mu;
    for (int k = 0; k < c.L; ++k) out_n[c.dofs[std::size_t(k)]] += b.out[k];
  });
}

void ComponentDerivatives::velocity_rows(const VectorView& q, const VectorView& v, double t,
                                         VectorOut out_m) {
  for_each_constraint(q, &v, nullptr, [&](ConstraintAt& c) {
    const auto G = c.jacobian(t);
    auto value = out_m.segment(c.r0, c.rows);
    c.con.time_derivative(c.b.q, t, value);
    value.noalias() += G * c.b.v;
    for (int r = 0; r < c.rows; ++r)
      if (c.skipped(r)) value[r] = 0.0;
  });
}

}  // namespace hamilton
