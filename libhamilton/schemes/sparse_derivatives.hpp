#pragma once
// Sparse Newton matrices for the SUNDIALS baselines (internal to
// libhamilton/schemes), so that their cost per step grows with the number of
// bodies as the endpoint step's does instead of with its square or cube.
//
// - SparseAssembly: entries (row, column, value) added in the same order at
//   every evaluation. The first evaluation fixes a compressed-column pattern
//   and each entry's slot in it; later ones only add values. The entries are
//   also kept in their own order, for products with the matrix.
// - ComponentDerivatives: the derivatives of the equations of motion
//   M a + G^T lambda = f(q, v, t), G v + g_t = 0 (and their time derivative
//   G a + bias = 0), component by component: each body, potential, force and
//   constraint adds only the entries of its own coordinates. Mass blocks,
//   potential Hessians, force Jacobians, G and sum mu_r d2g_r come from the
//   components' analytic functions; the q- and v-derivatives of a
//   constraint's bias and of G v + g_t by central differences over the
//   constraint's own coordinates (third derivatives no component provides).
//
// Rows left out (skip_row[r], redundant loop rows) add nothing.

#include <vector>

#include "hamilton/system.hpp"

namespace hamilton {

class SparseAssembly {
 public:
  SparseAssembly(int rows, int cols) : rows_(rows), cols_(cols) {}

  // Starts an evaluation: every value back to zero.
  void begin();
  void add(int row, int col, double value);
  // Ends an evaluation: the first one builds the pattern; later ones must
  // have added the same entries in the same order (std::logic_error if not).
  void finish();

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  // The compressed-column pattern and summed values (after finish()).
  int nonzeros() const { return int(row_index_.size()); }
  const std::vector<int>& col_starts() const { return col_start_; }
  const std::vector<int>& row_indices() const { return row_index_; }
  const std::vector<double>& values() const { return value_; }

  // out += scale * A x (x has cols() entries, out rows()).
  void multiply_add(const VectorView& x, double scale, VectorOut out) const;
  // f(row, col, value) for every entry, in the order added.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t e = 0; e < entry_slot_.size(); ++e)
      f(entry_row_[e], entry_col_[e], entry_value_[e]);
  }

 private:
  int rows_, cols_;
  bool fixed_ = false;
  std::size_t cursor_ = 0;
  std::vector<int> entry_row_, entry_col_, entry_slot_;
  std::vector<double> entry_value_;
  std::vector<int> col_start_, row_index_;
  std::vector<double> value_;
};

class ComponentDerivatives {
 public:
  explicit ComponentDerivatives(const System& system);

  // Rows of the system's constraints left out (empty: none).
  void set_skipped_rows(const std::vector<int>& rows);

  // Each adds its entries at (row0 + local row, col0 + local column), times scale.
  // The bodies' mass blocks M.
  void mass(SparseAssembly& out, int row0, int col0, double scale) const;
  // df/dq (columns from col_q) and df/dv (from col_v) of the applied force.
  void applied_force(const VectorView& q, const VectorView& v, double t, SparseAssembly& out,
                     int row0, int col_q, double scale_q, int col_v, double scale_v);
  // G (transposed: G^T, rows coordinates).
  void jacobian(const VectorView& q, double t, bool transposed, SparseAssembly& out, int row0,
                int col0, double scale);
  // d/dq (G^T mu) = sum_r mu_r d2g_r (coordinates square).
  void transpose_product_derivative(const VectorView& q, double t, const VectorView& mu,
                                    SparseAssembly& out, int row0, int col0, double scale);
  // d/dq and d/dv of bias(q, v, t) + G(q) a (constraint rows), a fixed.
  void acceleration_rows_derivative(const VectorView& q, const VectorView& v, const VectorView& a,
                                    double t, SparseAssembly& out, int row0, int col_q,
                                    double scale_q, int col_v, double scale_v);
  // d/dq of G(q) v + g_t(q, t) (constraint rows), v fixed.
  void velocity_rows_derivative(const VectorView& q, const VectorView& v, double t,
                                SparseAssembly& out, int row0, int col0, double scale);

  // out_n += G^T x (x one value per row), out_m = G v + g_t, without forming G.
  void transpose_times(const VectorView& q, double t, const VectorView& x, VectorOut out_n);
  void velocity_rows(const VectorView& q, const VectorView& v, double t, VectorOut out_m);

 private:
  struct Local {
    Vector q, v, a, mu, out, out2;
    Matrix block, block2;
  };
  // visit(ConstraintAt&) for every constraint, q (and v, a where not null)
  // gathered into its buffers (sparse_derivatives.cpp).
  struct ConstraintAt;
  template <class F>
  void for_each_constraint(const VectorView& q, const VectorView* v, const VectorView* a,
                           F&& visit);
  const System& system_;
  std::vector<char> skip_;  // per constraint row
  std::vector<Local> potentials_, forces_, constraints_;
};

}  // namespace hamilton
