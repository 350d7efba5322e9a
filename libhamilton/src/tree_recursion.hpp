#pragma once
// Linear algebra along a kinematic tree in O(nodes) (docs/theory.md,
// "Reduced unknowns", along the tree): the reduced step's products with the
// null-space matrix and the factorization of its Newton matrix, never formed
// densely.
//
// Node i (parents before children) has the twist t_i = (v_i, w_i) and its
// own increments nu_i (count_i <= 6); its twist follows its parent's,
//
//   t_i = Phi_i t_p + Psi_i nu_i,   Phi_i = [[I, X_i], [0, I]],
//
// (a root: t_p = 0), so the twists are t = W nu with W lower block
// triangular. W^T f of node wrenches f is one pass from the leaves up,
// W nu one pass from the roots down.

#include <vector>

#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
/// A node's Psi: 6 x count, count <= 6 (a free root: the identity; a point
/// body's free root: 6 x 3, its rotation rows zero).
using TwistMap = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
/// Small square blocks of at most 6 (a node's own increments).
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

/// The tree: each node's parent (-1: none) and its increments' columns.
struct TreeTopology {
  std::vector<int> parent, first, count;
  int unknowns = 0;
  int nodes() const { return int(parent.size()); }
};

/// Every node's X_i and Psi_i at one configuration.
struct TreeMaps {
  std::vector<Matrix3> X;
  std::vector<TwistMap> Psi;
  void resize(const TreeTopology& tree);
};

/// R = W^T f: R_i = Psi_i^T F_i with F_i = f_i + sum over children c of
/// Phi_c^T F_c. `f` is overwritten (it ends holding F).
void project_wrenches(const TreeTopology& tree, const TreeMaps& maps, std::vector<Vector6>& f,
                      VectorOut R);
/// The same pass on magnitudes: |Psi|^T and |Phi|^T (the term sizes of the
/// rows that project_wrenches() forms, for Newton's relative test).
void project_magnitudes(const TreeTopology& tree, const TreeMaps& maps, std::vector<Vector6>& f,
                        VectorOut R);
/// t = W nu.
void twists_of(const TreeTopology& tree, const TreeMaps& maps, const VectorView& nu,
               std::vector<Vector6>& t);

/// The matrix J = W_m^T D W_2 (+ a border) and its factorization in
/// O(nodes): W_m, W_2 from two sets of maps (the reduced step's midpoint and
/// endpoint), D a block matrix of 6 x 6 twist blocks that couples a node
/// with itself and with its parent. A border of m unknowns w closes the rest
/// (the cut rows' multipliers, couplings of nodes that are not parent and
/// child):
//
//   [ J      B_c ] [nu]   [r]
//   [ B_r    C   ] [w ] = [s],
//
/// solved by a Schur complement on w (m solves with J). The first
/// `external` border unknowns are the caller's; the others (zero right-hand
/// side) are internal to the matrix.
class TreeFactorization final : public StructuredMatrix {
 public:
  TreeFactorization(const TreeTopology& tree, int border, int external);

  /// D's blocks: node i with itself, D_{i,p} (node i's rows, its parent's
  /// twist) and D_{p,i}.
  Matrix6& diagonal(int i) { return D_[std::size_t(i)]; }
  Matrix6& to_parent(int i) { return Dup_[std::size_t(i)]; }
  Matrix6& from_parent(int i) { return Ddown_[std::size_t(i)]; }
  /// B_c (unknowns x border), B_r (border x unknowns), C (border x border).
  Matrix& border_columns() { return Bc_; }
  Matrix& border_rows() { return Br_; }
  Matrix& corner() { return C_; }
  /// Zeroes D and the border.
  void set_zero();
  /// The maps factorize() and multiply() use (they must outlive both calls).
  void set_maps(const TreeMaps& midpoint, const TreeMaps& endpoint);

  FactorStatus factorize() override;
  /// b, x: unknowns + external entries.
  void solve(const VectorView& b, VectorOut x) override;
  double pivot_ratio() const override { return pivot_ratio_; }
  /// y = (J with the internal border unknowns eliminated) x, x and y of
  /// unknowns + external entries: what factorize() inverts.
  void multiply(const VectorView& x, VectorOut y) const override;

 private:
  // J^-1 r on the tree alone (after factorize()), in place.
  void tree_solve(VectorOut r);
  const TreeTopology& tree_;
  const TreeMaps* m_ = nullptr;
  const TreeMaps* e_ = nullptr;
  TreeMaps fm_, fe_;  // the factorized matrix's
  int border_, external_;
  std::vector<Matrix6> D_, Dup_, Ddown_;
  // The elimination: articulated blocks, their couplings, each node's own pivot.
  std::vector<Matrix6> A_, L_;
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>> Mrow_;
  // A single increment's M row (transposed) and L Psi_2 column, in fixed sizes.
  std::vector<Vector6> row1_, column1_;
  std::vector<Eigen::PartialPivLU<SmallMatrix>> K_;
  std::vector<double> inverse_;  // a single increment's pivot, inverted
  std::vector<Vector6> b_, t_;
  std::vector<SmallVector> y_;
  Matrix Bc_, Br_, C_, Y_, S_;
  Vector row_scale_, col_scale_, w_, ws_, x0_;
  Eigen::PartialPivLU<Matrix> schur_;
  double pivot_ratio_ = 1.0;
};

}  // namespace hamilton
