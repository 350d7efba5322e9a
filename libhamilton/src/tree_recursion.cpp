#include "tree_recursion.hpp"

#include <cmath>
#include <limits>

namespace hamilton {

namespace {

// Phi^T F = (F_v, X^T F_v + F_w).
inline Vector6 phi_transpose(const Matrix3& X, const Vector6& F) {
  Vector6 out;
  out.head<3>() = F.head<3>();
  out.tail<3>() = X.transpose() * F.head<3>() + F.tail<3>();
  return out;
}

// Phi t = (t_v + X t_w, t_w).
inline Vector6 phi(const Matrix3& X, const Vector6& t) {
  Vector6 out;
  out.head<3>() = t.head<3>() + X * t.tail<3>();
  out.tail<3>() = t.tail<3>();
  return out;
}

// A Phi = [A_1, A_1 X + A_2] (A_1, A_2: A's column halves), without the
// products with Phi's identity and zero blocks.
inline Matrix6 times_phi(const Matrix6& A, const Matrix3& X) {
  Matrix6 out = A;
  out.rightCols<3>().noalias() += A.leftCols<3>() * X;
  return out;
}

// Phi^T A = [A^1; X^T A^1 + A^2] (A^1, A^2: A's row halves).
inline Matrix6 phi_transpose_times(const Matrix3& X, const Matrix6& A) {
  Matrix6 out = A;
  out.bottomRows<3>().noalias() += X.transpose() * A.topRows<3>();
  return out;
}

// The nearest power of two to 1 / m (1 for m = 0): scales without round-off.
double inverse_power_of_two(double m) {
  if (!(m > 0.0) || !std::isfinite(m)) return 1.0;
  int e = 0;
  std::frexp(m, &e);
  return std::ldexp(1.0, -e);
}

}  // namespace

void TreeMaps::resize(const TreeTopology& tree) {
  X.assign(std::size_t(tree.nodes()), Matrix3::Zero());
  Psi.resize(std::size_t(tree.nodes()));
  for (int i = 0; i < tree.nodes(); ++i)
    Psi[std::size_t(i)] = TwistMap::Zero(6, tree.count[std::size_t(i)]);
}

void project_wrenches(const TreeTopology& tree, const TreeMaps& maps, std::vector<Vector6>& f,
                      VectorOut R) {
  for (int i = tree.nodes(); i-- > 0;) {
    const std::size_t n = std::size_t(i);
    const Vector6& F = f[n];
    R.segment(tree.first[n], tree.count[n]).noalias() = maps.Psi[n].transpose() * F;
    if (const int p = tree.parent[n]; p >= 0) f[std::size_t(p)] += phi_transpose(maps.X[n], F);
  }
}

void project_magnitudes(const TreeTopology& tree, const TreeMaps& maps, std::vector<Vector6>& f,
                        VectorOut R) {
  for (int i = tree.nodes(); i-- > 0;) {
    const std::size_t n = std::size_t(i);
    const Vector6& F = f[n];
    R.segment(tree.first[n], tree.count[n]).noalias() = maps.Psi[n].cwiseAbs().transpose() * F;
    if (const int p = tree.parent[n]; p >= 0) {
      Vector6& G = f[std::size_t(p)];
      G.head<3>() += F.head<3>();
      G.tail<3>() += maps.X[n].cwiseAbs().transpose() * F.head<3>() + F.tail<3>();
    }
  }
}

void twists_of(const TreeTopology& tree, const TreeMaps& maps, const VectorView& nu,
               std::vector<Vector6>& t) {
  for (int i = 0; i < tree.nodes(); ++i) {
    const std::size_t n = std::size_t(i);
    t[n].noalias() = maps.Psi[n] * nu.segment(tree.first[n], tree.count[n]);
    if (const int p = tree.parent[n]; p >= 0) t[n] += phi(maps.X[n], t[std::size_t(p)]);
  }
}

TreeFactorization::TreeFactorization(const TreeTopology& tree, int border, int external)
    : tree_(tree), border_(border), external_(external) {
  const std::size_t n = std::size_t(tree.nodes());
  D_.assign(n, Matrix6::Zero());
  Dup_.assign(n, Matrix6::Zero());
  Ddown_.assign(n, Matrix6::Zero());
  A_.assign(n, Matrix6::Zero());
  L_.assign(n, Matrix6::Zero());
  Mrow_.resize(n);
  row1_.assign(n, Vector6::Zero());
  column1_.assign(n, Vector6::Zero());
  K_.resize(n);
  y_.resize(n);
  inverse_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = tree.count[i];
    Mrow_[i].setZero(c, 6);
    K_[i] = Eigen::PartialPivLU<SmallMatrix>(c);
    y_[i].setZero(c);
  }
  b_.assign(n, Vector6::Zero());
  fm_.resize(tree);
  fe_.resize(tree);
  t_.assign(n, Vector6::Zero());
  const int k = tree.unknowns;
  Bc_ = Matrix::Zero(k, border);
  Br_ = Matrix::Zero(border, k);
  C_ = Matrix::Zero(border, border);
  Y_ = Matrix::Zero(k, border);
  S_ = Matrix::Zero(border, border);
  row_scale_ = Vector::Ones(border);
  col_scale_ = Vector::Ones(border);
  w_ = Vector::Zero(border);
  ws_ = Vector::Zero(border);
  x0_ = Vector::Zero(k);
  schur_ = Eigen::PartialPivLU<Matrix>(border);
}

void TreeFactorization::set_zero() {
  for (std::size_t i = 0; i < D_.size(); ++i) {
    D_[i].setZero();
    Dup_[i].setZero();
    Ddown_[i].setZero();
  }
  Bc_.setZero();
  Br_.setZero();
  C_.setZero();
}

void TreeFactorization::set_maps(const TreeMaps& midpoint, const TreeMaps& endpoint) {
  m_ = &midpoint;
  e_ = &endpoint;
}

// From the leaves up, node c with its subtree's increments eliminated has
// F_c = A_c t_c + D_{c,p} t_p + b_c (F_c: the wrench its rows project);
// eliminating nu_c by its rows Psi_m^T F_c = r_c, with t_c = Phi_2 t_p +
// Psi_2 nu_c, leaves the parent a term linear in t_p (docs/theory.md).
FactorStatus TreeFactorization::factorize() {
  // Solves with this factorization (Newton's polish) come after the maps moved on.
  fm_.X = m_->X;
  fm_.Psi = m_->Psi;
  fe_.X = e_->X;
  fe_.Psi = e_->Psi;
  const TreeMaps& m = fm_;
  const TreeMaps& e = fe_;
  const int n = tree_.nodes();
  for (int i = 0; i < n; ++i) A_[std::size_t(i)] = D_[std::size_t(i)];
  double max_pivot = 0.0, min_pivot = std::numeric_limits<double>::infinity();
  for (int i = n; i-- > 0;) {
    const std::size_t c = std::size_t(i);
    const Matrix6& A = A_[c];
    if (!A.allFinite()) return FactorStatus::NonFinite;
    const int cnt = tree_.count[c];
    if (cnt == 1) {  // a revolute or prismatic joint: a scalar pivot, in fixed sizes
      const Vector6 pm = m.Psi[c].col(0), pe = e.Psi[c].col(0);
      const Vector6 Ape = A * pe;
      const double K = pm.dot(Ape);
      const double scale = pm.cwiseAbs().dot(A.cwiseAbs() * pe.cwiseAbs());
      if (!(scale > 0.0) || !(std::abs(K) > 1e-14 * scale)) return FactorStatus::Singular;
      inverse_[c] = 1.0 / K;
      max_pivot = std::max(max_pivot, std::abs(K) / scale);
      min_pivot = std::min(min_pivot, std::abs(K) / scale);
      const int p = tree_.parent[c];
      if (p < 0) continue;
      // As below without forming L: L Phi_2 + Phi_m^T D_{c,p} = D_{p,c} Phi_2 +
      // Phi_m^T AP and L Psi_2 = D_{p,c} Psi_2 + Phi_m^T (A Psi_2).
      Matrix6 AP = A + Dup_[c];
      AP.rightCols<3>().noalias() += A.leftCols<3>() * e.X[c];
      row1_[c].noalias() = AP.transpose() * pm;
      column1_[c] = phi_transpose(m.X[c], Ape);
      column1_[c].noalias() += Ddown_[c] * pe;
      Matrix6& Ap = A_[std::size_t(p)];
      Ap += Ddown_[c] + AP;
      Ap.rightCols<3>().noalias() += Ddown_[c].leftCols<3>() * e.X[c];
      Ap.bottomRows<3>().noalias() += m.X[c].transpose() * AP.topRows<3>();
      Ap.noalias() -= column1_[c] * (inverse_[c] * row1_[c]).transpose();
      continue;
    }
    if (cnt > 0) {
      const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> APsi = A * e.Psi[c];
      const SmallMatrix K = m.Psi[c].transpose() * APsi;
      K_[c].compute(K);
      const auto d = K_[c].matrixLU().diagonal().cwiseAbs();
      const double scale = K.cwiseAbs().maxCoeff();
      if (!(scale > 0.0) || d.minCoeff() <= 1e-14 * scale) return FactorStatus::Singular;
      max_pivot = std::max(max_pivot, d.maxCoeff() / scale);
      min_pivot = std::min(min_pivot, d.minCoeff() / scale);
    }
    const int p = tree_.parent[c];
    if (p < 0) continue;
    // The parent gains L Gam + Phi_m^T D_{c,p}, with Gam = Phi_2 - Psi_2 K^-1 M
    // and L = D_{p,c} + Phi_m^T A: L Gam as L Phi_2 - (L Psi_2) K^-1 M, the
    // products with Phi by its blocks.
    const Matrix6 AP = times_phi(A, e.X[c]) + Dup_[c];
    L_[c] = Ddown_[c] + phi_transpose_times(m.X[c], A);
    Matrix6& Ap = A_[std::size_t(p)];
    Ap += times_phi(L_[c], e.X[c]);
    if (cnt > 0) {
      Mrow_[c].noalias() = m.Psi[c].transpose() * AP;
      const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> KM = K_[c].solve(Mrow_[c]);
      const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> LPsi = L_[c] * e.Psi[c];
      Ap.noalias() -= LPsi * KM;
    }
    Ap += phi_transpose_times(m.X[c], Dup_[c]);
  }
  pivot_ratio_ = max_pivot > 0.0 ? min_pivot / max_pivot : 1.0;
  if (border_ == 0) return FactorStatus::Ok;
  if (!Bc_.allFinite() || !Br_.allFinite() || !C_.allFinite()) return FactorStatus::NonFinite;
  // The Schur complement on the border, equilibrated (its rows mix units).
  Y_ = Bc_;
  for (int j = 0; j < border_; ++j) tree_solve(Y_.col(j));
  S_ = C_;
  S_.noalias() -= Br_ * Y_;
  for (int i = 0; i < border_; ++i)
    row_scale_[i] = inverse_power_of_two(S_.row(i).cwiseAbs().maxCoeff());
  S_.array().colwise() *= row_scale_.array();
  for (int j = 0; j < border_; ++j)
    col_scale_[j] = inverse_power_of_two(S_.col(j).cwiseAbs().maxCoeff());
  S_.array().rowwise() *= col_scale_.array().transpose();
  schur_.compute(S_);
  const auto d = schur_.matrixLU().diagonal().cwiseAbs();
  const double dmax = d.maxCoeff();
  if (!(dmax > 0.0) || d.minCoeff() < 1e-15 * dmax) return FactorStatus::Singular;
  pivot_ratio_ = std::min(pivot_ratio_, d.minCoeff() / dmax);
  return FactorStatus::Ok;
}

void TreeFactorization::tree_solve(VectorOut r) {
  const TreeMaps& m = fm_;
  const TreeMaps& e = fe_;
  const int n = tree_.nodes();
  for (auto& b : b_) b.setZero();
  for (int i = n; i-- > 0;) {
    const std::size_t c = std::size_t(i);
    const int cnt = tree_.count[c];
    const int p = tree_.parent[c];
    if (cnt == 1) {  // (fixed sizes, as in factorize())
      const double y = inverse_[c] * (r[tree_.first[c]] - m.Psi[c].col(0).dot(b_[c]));
      y_[c][0] = y;
      if (p < 0) continue;
      b_[std::size_t(p)] += column1_[c] * y;
      b_[std::size_t(p)] += phi_transpose(m.X[c], b_[c]);
      continue;
    }
    if (cnt > 0) {
      SmallVector rr = r.segment(tree_.first[c], cnt);
      rr.noalias() -= m.Psi[c].transpose() * b_[c];
      y_[c] = K_[c].solve(rr);
    }
    if (p < 0) continue;
    Vector6 gam = Vector6::Zero();
    if (cnt > 0) gam.noalias() = e.Psi[c] * y_[c];
    b_[std::size_t(p)].noalias() += L_[c] * gam;
    b_[std::size_t(p)] += phi_transpose(m.X[c], b_[c]);
  }
  for (int i = 0; i < n; ++i) {
    const std::size_t c = std::size_t(i);
    const int cnt = tree_.count[c];
    const int p = tree_.parent[c];
    if (cnt == 1) {
      double x = y_[c][0];
      if (p >= 0) {
        x -= inverse_[c] * row1_[c].dot(t_[std::size_t(p)]);
        t_[c] = phi(e.X[c], t_[std::size_t(p)]) + e.Psi[c].col(0) * x;
      } else {
        t_[c] = e.Psi[c].col(0) * x;
      }
      r[tree_.first[c]] = x;
      continue;
    }
    SmallVector x = y_[c];
    if (p >= 0 && cnt > 0) {
      const SmallVector Mt = Mrow_[c] * t_[std::size_t(p)];
      x.noalias() -= K_[c].solve(Mt);
    }
    t_[c] = p >= 0 ? phi(e.X[c], t_[std::size_t(p)]) : Vector6::Zero();
    if (cnt > 0) {
      t_[c].noalias() += e.Psi[c] * x;
      r.segment(tree_.first[c], cnt) = x;
    }
  }
}

void TreeFactorization::solve(const VectorView& b, VectorOut x) {
  const int k = tree_.unknowns;
  x0_ = b.head(k);
  tree_solve(x0_);
  if (border_ == 0) {
    x.head(k) = x0_;
    return;
  }
  w_.setZero();
  w_.head(external_) = b.segment(k, external_);
  w_.noalias() -= Br_ * x0_;
  ws_ = row_scale_.cwiseProduct(w_);
  w_ = schur_.solve(ws_);  // (not in place: Eigen's in-place permutation allocates)
  w_ = col_scale_.cwiseProduct(w_);
  x.head(k) = x0_;
  x.head(k).noalias() -= Y_ * w_;
  x.segment(k, external_) = w_.head(external_);
}

void TreeFactorization::multiply(const VectorView& x, VectorOut y) const {
  const TreeMaps& m = *m_;
  const TreeMaps& e = *e_;
  const int k = tree_.unknowns, n = tree_.nodes();
  std::vector<Vector6> t(static_cast<std::size_t>(n)),
      f(static_cast<std::size_t>(n), Vector6::Zero());
  twists_of(tree_, e, x.head(k), t);
  for (int i = 0; i < n; ++i) {
    const std::size_t c = std::size_t(i);
    f[c] += D_[c] * t[c];
    if (const int p = tree_.parent[c]; p >= 0) {
      f[c] += Dup_[c] * t[std::size_t(p)];
      f[std::size_t(p)] += Ddown_[c] * t[c];
    }
  }
  Vector full = Vector::Zero(k + border_);
  full.head(k) = x.head(k);
  full.segment(k, external_) = x.segment(k, external_);
  // The internal border unknowns solve their rows: C_ii w_i = -B_r,i nu - C_ie w_e.
  const int internal = border_ - external_;
  if (internal > 0) {
    Vector rhs = -Br_.bottomRows(internal) * x.head(k) -
                 C_.bottomLeftCorner(internal, external_) * x.segment(k, external_);
    full.tail(internal) = C_.bottomRightCorner(internal, internal).lu().solve(rhs);
  }
  Vector R(k);
  project_wrenches(tree_, m, f, R);
  y.head(k) = R + Bc_ * full.tail(border_);
  y.segment(k, external_) =
      Br_.topRows(external_) * x.head(k) + C_.topRows(external_) * full.tail(border_);
}

}  // namespace hamilton
