#include "step_assembler.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "small_dense_lu.hpp"
#include "unknown_blocks.hpp"

namespace hamilton {

StepAssembler::StepAssembler(const System& system, ConstraintPlacement placement,
                             const std::vector<bool>& active)
    : sys_(system),
      placement_(placement),
      n_(system.coordinate_count()),
      m_(system.constraint_count()),
      q2_(n_),
      qm_(n_),
      vm_(n_),
      y_row_(static_cast<std::size_t>(m_ + system.unilateral_row_count()), -1),
      mode_(static_cast<std::size_t>(system.unilateral_row_count()), UnilateralMode::Inactive) {
  int next = n_;
  for (int r = 0; r < m_; ++r)
    if (active[static_cast<std::size_t>(r)]) y_row_[static_cast<std::size_t>(r)] = next++;
  for (std::size_t r = static_cast<std::size_t>(m_); r < y_row_.size(); ++r) y_row_[r] = next++;
  size_ = next;
  for (const auto& b : system.bodies()) {
    mass_scale_ = std::max(mass_scale_, b->mass_matrix().diagonal().maxCoeff());
    mass_masks_.push_back(nonzero_mask(b->mass_matrix()));
  }
  for (std::size_t c = 0; c < system.constraints().size(); ++c)
    all_.push_back({system.constraints()[c].get(), system.row_offset(c), -1});
  for (std::size_t c = 0; c < system.unilateral_constraints().size(); ++c) {
    const int u = system.unilateral_row_offset(c);
    all_.push_back({system.unilateral_constraints()[c].get(), m_ + u, u});
  }
  for (const RowBlock& rb : all_) {
    constraint_patterns_.push_back(constraint_pattern(*rb.c));
    // A sliding contact's tangential rows mix both tangents' Jacobians (a
    // rolling one's the normal's too: ds/dq2 has n's entries).
    BlockMask& G = constraint_patterns_.back().G;
    const auto k = static_cast<std::size_t>(rb.c->local_size());
    if (rb.unilateral >= 0 && rb.c->friction_coefficient() > 0.0 && !G.empty())
      for (std::size_t j = 0; j < k; ++j) {
        const bool any = G[k + j] || G[2 * k + j] || (rb.c->rolls() && G[j]);
        G[k + j] = any;
        G[2 * k + j] = any;
      }
  }
}

int StepAssembler::constraint_row(int y_index) const {
  for (int r = 0; r < static_cast<int>(y_row_.size()); ++r)
    if (y_row(r) == y_index) return r;
  return -1;
}

std::vector<std::pair<int, int>> StepAssembler::pattern() const {
  std::vector<std::pair<int, int>> e;
  for (std::size_t i = 0; i < sys_.bodies().size(); ++i) {
    const auto& b = *sys_.bodies()[i];
    auto idx = index_range(b.offset(), b.coordinate_count());
    add_block_pattern(e, idx, idx, mass_masks_[i]);
  }
  for (const auto& p : sys_.potentials())
    if (!p->has_zero_hessian()) add_block_pattern(e, p->dofs(), p->dofs());
  for (const auto& f : sys_.forces()) add_block_pattern(e, f->dofs(), f->dofs());
  for (std::size_t c = 0; c < all_.size(); ++c) {
    const auto& con = *all_[c].c;
    const ConstraintPattern& cp = constraint_patterns_[c];
    auto rows = y_rows(all_[c].first_row, con.rows());
    add_block_pattern(e, con.dofs(), rows, transposed_mask(cp.G, con.rows(), con.local_size()));
    add_block_pattern(e, rows, con.dofs(), cp.G);
    add_block_pattern(e, con.dofs(), con.dofs(), cp.H);
    // A unilateral row's (mu, mu) entry (1 while inactive: mu = 0) is the
    // diagonal JacobianMatrix always stores, not a structural non-zero: while
    // active it is zero, and the block order must not take it for a pivot.
    if (all_[c].unilateral >= 0 && con.friction_coefficient() > 0.0)
      for (int k = 1; k <= 2; ++k) e.emplace_back(rows[k], rows[0]);  // sliding: mu_t(mu_n)
  }
  return e;
}

// A unilateral row's multiplier is a block of its own (unknown_blocks.hpp).
std::vector<int> StepAssembler::blocks() const { return unknown_blocks(sys_, y_row_, size_); }

void StepAssembler::bind(const JacobianMatrix& J) {
  bodies_.clear();
  for (std::size_t i = 0; i < sys_.bodies().size(); ++i) {
    const Body* b = sys_.bodies()[i].get();
    auto idx = index_range(b->offset(), b->coordinate_count());
    BodyWork w{b, make_block_slots(J, idx, idx, mass_masks_[i]), {}};
    for (const BlockSlots::Entry& e : w.slots.entries) w.mass.push_back(b->mass_matrix()(e.i, e.j));
    w.diagonal = static_cast<int>(w.slots.entries.size()) == b->coordinate_count();
    for (std::size_t k = 0; k < w.slots.entries.size(); ++k)
      w.diagonal = w.diagonal && w.slots.entries[k].i == static_cast<int>(k) &&
                   w.slots.entries[k].j == static_cast<int>(k);
    bodies_.push_back(std::move(w));
  }
  potentials_.clear();
  for (const auto& p : sys_.potentials()) {
    const int k = p->local_size();
    scratch_.reserve_vectors(k);
    PotentialWork w{p.get(), {}, p->has_zero_hessian()};
    // No Hessian storage for a zero Hessian: gravity spans every body, and
    // k x k would be 115 GB for a 10000-link chain.
    if (!p->has_zero_hessian()) {
      scratch_.reserve_square(k);
      w.slots = make_block_slots(J, p->dofs(), p->dofs());
    }
    potentials_.push_back(std::move(w));
  }
  forces_.clear();
  for (const auto& f : sys_.forces()) {
    const int k = f->local_size();
    scratch_.reserve_vectors(k);
    scratch_.reserve_square(k);
    forces_.push_back({f.get(), make_block_slots(J, f->dofs(), f->dofs())});
  }
  constraints_.clear();
  for (std::size_t c = 0; c < all_.size(); ++c) {
    const auto& con = *all_[c].c;
    const int k = con.local_size();
    const int r = con.rows();
    scratch_.reserve_vectors(std::max(k, r));
    scratch_.reserve_rows(r * k);
    // A constant Hessian is contracted from its non-zeros: no dense k x k per iteration.
    if (!con.has_constant_hessian()) scratch_.reserve_square(k);
    auto rows = y_rows(all_[c].first_row, r);
    const ConstraintPattern& cp = constraint_patterns_[c];
    constraints_.push_back({&con,
                            r,
                            con.has_constant_hessian(),
                            rows,
                            make_block_slots(J, con.dofs(), rows, transposed_mask(cp.G, r, k)),
                            make_block_slots(J, rows, con.dofs(), cp.G),
                            make_block_slots(J, con.dofs(), con.dofs(), cp.H),
                            {},
                            all_[c].unilateral,
                            {},
                            {}});
    for (int i = 0; i < r; ++i) constraints_.back().constant_terms.push_back(con.constant_terms(i));
    if (all_[c].unilateral >= 0)
      for (int yr : rows) constraints_.back().diagonal_slots.push_back(J.slot(yr, yr));
    if (all_[c].unilateral >= 0 && con.friction_coefficient() > 0.0) {
      constraints_.back().friction = con.friction_coefficient();
      for (int t = 1; t <= 2; ++t)
        constraints_.back().friction_slots[t - 1] =
            J.slot(rows[static_cast<std::size_t>(t)], rows[0]);
    }
    if (con.has_constant_hessian())
      constraints_.back().constant_hessian =
          constant_hessian_terms(con, constraints_.back().H_slots);
  }
  for (PotentialWork& pw : potentials_) make_view(*pw.p, q2_, pw.views.q2);
  for (ConstraintWork& cw : constraints_) make_view(*cw.c, q2_, cw.views.q2);
  q1_views_of_ = nullptr;  // made by the next set_step()
}

void StepAssembler::make_view(const Element& e, const Vector& global,
                              std::optional<VectorView>& view) {
  view.reset();
  if (const int start = e.contiguous_start(); start >= 0)
    view.emplace(global.segment(start, e.local_size()));
}

void StepAssembler::set_step(double t1, double h, const Vector& q1, const Vector& v1) {
  t1_ = t1;
  h_ = h;
  q1_ = &q1;
  v1_ = &v1;
  if (q1.data() != q1_views_of_) {
    for (PotentialWork& pw : potentials_) make_view(*pw.p, q1, pw.views.q1);
    for (ConstraintWork& cw : constraints_) make_view(*cw.c, q1, cw.views.q1);
    q1_views_of_ = q1.data();
  }
}

void StepAssembler::increment_floor(const Vector& y, Vector& floor) {
  // Increments are judged against the step itself, and against the
  // round-off of positions: q2 = q1 + dq cannot resolve |dq| changes below
  // eps |q1|, and mu (~ M dq) inherits that absolute noise. Plain loops: at
  // a particle's few unknowns Eigen's reductions cost several times these.
  const double* q1 = q1_->data();
  const double* yv = y.data();
  double q_scale = 0.0, dq_scale = 0.0, mu_scale = 0.0;
  for (int i = 0; i < n_; ++i) {
    q_scale = std::max(q_scale, std::abs(q1[i]));
    dq_scale = std::max(dq_scale, std::abs(yv[i]));
  }
  for (int i = n_; i < size_; ++i) mu_scale = std::max(mu_scale, std::abs(yv[i]));
  const double tiny = std::numeric_limits<double>::min();
  const double dq_floor = 1e-6 * dq_scale + 1e-5 * q_scale + tiny;
  const double mu_floor = 1e-6 * mu_scale + 1e-5 * mass_scale_ * q_scale + tiny;
  double* f = floor.data();
  for (int i = 0; i < n_; ++i) f[i] = dq_floor;
  for (int i = n_; i < size_; ++i) f[i] = mu_floor;  // multipliers of the rows kept
}

inline VectorView StepAssembler::local_part(const Element& e, const Vector& global,
                                            std::vector<double>& buffer) {
  const int k = e.local_size();
  if (const int start = e.contiguous_start(); start >= 0) return global.segment(start, k);
  auto local = Scratch::vector(buffer, k);
  gather(e, global, local);
  return local;
}

// Inline: evaluate() calls it per component (as a function defined in its class was).
inline void StepAssembler::scatter_add(const std::vector<int>& dofs,
                                       const Eigen::Map<Vector>& local, double scale, Vector& R,
                                       Vector& S) {
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    const double x = scale * local[static_cast<Index>(k)];
    R[dofs[k]] += x;
    S[dofs[k]] += std::abs(x);
  }
}

namespace {

// out = a + b over n entries (N > 0: n == N, known at compile time).
template <int N>
void add_into(int n, const double* __restrict a, const double* __restrict b,
              double* __restrict out) {
  if constexpr (N > 0) n = N;
  for (int i = 0; i < n; ++i) out[i] = a[i] + b[i];
}

// a = b = 0 over n entries (N as above).
template <int N>
void zero_both(int n, double* __restrict a, double* __restrict b) {
  if constexpr (N > 0) n = N;
  for (int i = 0; i < n; ++i) a[i] = b[i] = 0.0;
}

}  // namespace

void StepAssembler::evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) {
  const Vector& q1 = *q1_;
  const Vector& v1 = *v1_;
  const double h = h_;
  const double c = 0.5 * h * h;  // the rows are (h^2/2) times the force balance
  const double tm = t1_ + 0.5 * h;
  const double t2 = t1_ + h;
  const auto dq = y.head(n_);
  // Unrolled at a particle's few unknowns, where Eigen's set-up, a loop's
  // alias checks and memset cost more than the arithmetic.
  with_unrolled_size(n_, [&](auto N) { add_into<N>(n_, q1.data(), y.data(), q2_.data()); });
  with_unrolled_size(size_, [&](auto N) { zero_both<N>(size_, R.data(), S.data()); });
  if (!forces_.empty()) {  // only forces are evaluated at the midpoint state
    qm_ = q1 + 0.5 * dq;
    vm_ = dq / h;
  }
  double* values = J ? J->values() : nullptr;

  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodyWork& bw = bodies_[b];
    if (b + 1 < bodies_.size()) bodies_[b + 1].prefetch();
    // M (dq - h v1) over the mass block's non-zeros (row-major, as the
    // slots list them): a rigid body's 12 of 144.
    const int o = bw.body->offset();
    const auto& entries = bw.slots.entries;
    if (bw.diagonal) {  // the same sums, one term each
      for (std::size_t e = 0; e < entries.size(); ++e) {
        const int j = o + static_cast<int>(e);
        const double m = bw.mass[e];
        R[j] += m * (dq[j] - h * v1[j]);
        S[j] += std::abs(m) * (std::abs(dq[j]) + std::abs(h * v1[j]));
      }
    }
    std::size_t e = bw.diagonal ? entries.size() : 0;
    while (e < entries.size()) {
      const int i = entries[e].i;
      double r = 0.0, s = 0.0;
      for (; e < entries.size() && entries[e].i == i; ++e) {
        const int j = o + entries[e].j;
        const double m = bw.mass[e];
        r += m * (dq[j] - h * v1[j]);
        s += std::abs(m) * (std::abs(dq[j]) + std::abs(h * v1[j]));  // h < 0 in compositions
      }
      R[o + i] += r;
      S[o + i] += s;
    }
    if (values)
      for (std::size_t k = 0; k < entries.size(); ++k) values[entries[k].slot] += bw.mass[k];
  }

  Scratch& w = scratch_;
  for (const auto& pw : potentials_) {
    const int k = pw.p->local_size();
    auto dV = w.vector(w.c, k);
    // Views made once: each conversion at a call makes a temporary Ref
    // (construction and destruction), which at a particle's few coordinates
    // cost as much as the arithmetic.
    std::optional<VectorView> gathered1, gathered2;
    const VectorView& q1l =
        pw.views.q1 ? *pw.views.q1 : gathered1.emplace(local_part(*pw.p, q1, w.a));
    const VectorView& q2l =
        pw.views.q2 ? *pw.views.q2 : gathered2.emplace(local_part(*pw.p, q2_, w.b));
    pw.p->discrete_gradient(q1l, q2l, dV);
    scatter_add(pw.p->dofs(), dV, c, R, S);
    if (values && !pw.zero_hessian) {
      auto H = w.matrix(w.square, k, k);
      pw.p->discrete_gradient_derivative(q1l, q2l, H);
      pw.slots.add(values, H, c);
    }
  }

  for (const auto& fw : forces_) {
    const int k = fw.f->local_size();
    auto Q = w.vector(w.c, k);
    const VectorView qml = local_part(*fw.f, qm_, w.a);
    const VectorView vml = local_part(*fw.f, vm_, w.b);
    fw.f->evaluate(qml, vml, tm, Q);
    scatter_add(fw.f->dofs(), Q, -c, R, S);
    if (values) {
      auto dQ_dq = w.matrix(w.square, k, k), dQ_dv = w.matrix(w.square2, k, k);
      fw.f->jacobians(qml, vml, tm, dQ_dq, dQ_dv);
      // d Q(qm, vm)/d dq = dQ/dq / 2 + dQ/dv / h
      fw.slots.add(values, dQ_dq, -0.5 * c);
      fw.slots.add(values, dQ_dv, -c / h);
    }
  }

  for (std::size_t ci = 0; ci < constraints_.size(); ++ci) {
    const ConstraintWork& cw = constraints_[ci];
    if (ci + 1 < constraints_.size()) constraints_[ci + 1].prefetch();
    const Constraint& con = *cw.c;
    const int r = cw.rows;
    const int k = con.local_size();
    auto qml = w.vector(w.c, k);
    auto mus = w.vector(w.d, r), g = w.vector(w.e, r);
    auto Gd = w.matrix(w.rows, r, k), G = w.matrix(w.rows2, r, k);
    for (int i = 0; i < r; ++i) {
      const int yr = cw.y_rows[static_cast<std::size_t>(i)];
      mus[i] = yr >= 0 ? y[yr] : 0.0;
    }
    // Once, as the potentials' views.
    std::optional<VectorView> gathered1, gathered2;
    const VectorView& q1l =
        cw.views.q1 ? *cw.views.q1 : gathered1.emplace(local_part(con, q1, w.a));
    const VectorView& q2l =
        cw.views.q2 ? *cw.views.q2 : gathered2.emplace(local_part(con, q2_, w.b));
    const VectorView mu(mus);
    con.discrete_gradient(q1l, q2l, tm, Gd);
    const auto& dofs = con.dofs();
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      double f = 0.0, s = 0.0;
      for (int i = 0; i < r; ++i) {
        f += Gd(i, static_cast<Index>(j)) * mu[i];
        s += std::abs(Gd(i, static_cast<Index>(j)) * mu[i]);
      }
      R[dofs[j]] += f;
      S[dofs[j]] += s;
    }
    // The constraint rows, at the step end or at the midpoint.
    const bool end = placement_ == ConstraintPlacement::EndPoint;
    if (!end) qml = 0.5 * (q1l + q2l);
    const VectorView qc = end ? q2l : qml;
    const double tc = end ? t2 : tm;
    con.evaluate(qc, tc, g);
    con.jacobian(qc, tc, G);
    for (int i = 0; i < r; ++i) {
      const int yr = cw.y_rows[static_cast<std::size_t>(i)];
      if (yr < 0) continue;
      if (cw.unilateral >= 0 && !solved(mode_[static_cast<std::size_t>(cw.unilateral + i)])) {
        R[yr] = mu[i];  // an inactive (or implied) unilateral row: lambda = 0
        S[yr] = std::abs(mu[i]);
        G.row(i).setZero();
        if (values) values[cw.diagonal_slots[static_cast<std::size_t>(i)]] += 1.0;
        continue;
      }
      R[yr] = g[i];
      double s = std::abs(g[i]) + cw.constant_terms[static_cast<std::size_t>(i)];
      for (Index j = 0; j < k; ++j) s += std::abs(G(i, j) * qc[j]);
      S[yr] = s;
    }
    if (cw.friction > 0.0) friction_rows(cw, q1l, q2l, g, mu, values, G, R, S);
    if (values) {
      cw.GdT_slots.add_transposed(values, Gd, 1.0);
      cw.G_slots.add(values, G, end ? 1.0 : 0.5);
      if (cw.constant) {
        cw.constant_hessian.add(values, mu);
      } else {
        auto H = w.matrix(w.square, k, k);
        con.discrete_gradient_derivative(q1l, q2l, tm, mu, H);
        cw.H_slots.add(values, H, 1.0);
      }
    }
  }
}

void StepAssembler::friction_rows(const ConstraintWork& cw, const VectorView& q1l,
                                  const VectorView& q2l, const VectorView& g, const VectorView& mu,
                                  double* values, MatrixOut G, Vector& R, Vector& S) {
  // Rows 1 and 2 of a frictional contact (hamilton/coulomb_friction.hpp):
  // both sliding, or each held or implied (held by dependency); inactive and
  // implied ones were handled with the gaps.
  const UnilateralMode modes[2] = {mode_[static_cast<std::size_t>(cw.unilateral + 1)],
                                   mode_[static_cast<std::size_t>(cw.unilateral + 2)]};
  const bool held = modes[0] == UnilateralMode::Held || modes[1] == UnilateralMode::Held;
  if (!held && modes[0] != UnilateralMode::Sliding) return;
  auto g1 = scratch_.vector(scratch_.f, cw.c->rows());
  cw.c->evaluate(q1l, t1_, g1);
  double s[2] = {g[1] - g1[1], g[2] - g1[2]};
  if (cw.c->rolls()) {  // s = W(qm) dq, and G's tangential rows its derivative
    Eigen::Vector2d slip;
    cw.c->rolling_slip(q1l, q2l, slip, G.middleRows(1, 2));
    s[0] = slip[0];
    s[1] = slip[1];
  }
  const int yt[2] = {cw.y_rows[1], cw.y_rows[2]};
  if (held) {  // no slip: g_t(q2) - g_t(q1) = 0, Jacobian G(q2)
    for (int k = 0; k < 2; ++k) {
      if (modes[k] != UnilateralMode::Held) continue;
      R[yt[k]] = s[k];
      S[yt[k]] += std::abs(g1[k + 1]);
    }
    return;
  }
  // Sliding: mu_t + mu_f mu_n s/|s|_eps = 0 (mu = (h^2/2) lambda for all three),
  // with the direction of the slip's velocity s/h: a step taken backward
  // (h < 0) retraces the forward one, so the step stays its own adjoint.
  const double norm = std::sqrt(s[0] * s[0] + s[1] * s[1] + kSlipSmoothing * kSlipSmoothing);
  const double mu_f = h_ > 0.0 ? cw.friction : -cw.friction, mu_n = mu[0];
  for (int k = 0; k < 2; ++k) {
    const double law = mu_f * mu_n * s[k] / norm;
    R[yt[k]] = mu[k + 1] + law;
    S[yt[k]] = std::abs(mu[k + 1]) + std::abs(law);
  }
  if (!values) return;
  // d/d dq: mu_f mu_n (I/|s| - s s^T/|s|^3) dG_t; d/d mu_n: mu_f s/|s|; d/d mu_t: 1.
  const double a = mu_f * mu_n / norm, b = a / (norm * norm);
  for (Index j = 0; j < G.cols(); ++j) {
    const double x1 = G(1, j), x2 = G(2, j);
    G(1, j) = (a - b * s[0] * s[0]) * x1 - b * s[0] * s[1] * x2;
    G(2, j) = -b * s[1] * s[0] * x1 + (a - b * s[1] * s[1]) * x2;
  }
  for (int k = 0; k < 2; ++k) {
    values[cw.friction_slots[k]] += mu_f * s[k] / norm;
    values[cw.diagonal_slots[static_cast<std::size_t>(k + 1)]] += 1.0;
  }
}

std::vector<int> StepAssembler::y_rows(int first_row, int count) const {
  std::vector<int> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) v[static_cast<std::size_t>(i)] = y_row(first_row + i);
  return v;
}

StepAssembler::ConstantHessian StepAssembler::constant_hessian_terms(const Constraint& con,
                                                                     const BlockSlots& slots) {
  const int k = con.local_size();
  const int r = con.rows();
  std::vector<Matrix> rows(static_cast<std::size_t>(r), Matrix(k, k));
  const Vector q = Vector::Zero(k);  // any q: the Hessian does not depend on it
  Vector unit = Vector::Zero(r);
  for (int i = 0; i < r; ++i) {
    unit.setZero();
    unit[i] = 1.0;
    con.hessian_contract(q, 0.0, unit, rows[static_cast<std::size_t>(i)]);
  }
  ConstantHessian h;
  for (const BlockSlots::Entry& e : slots.entries) {
    for (int i = 0; i < r; ++i)
      if (const double v = rows[static_cast<std::size_t>(i)](e.i, e.j); v != 0.0)
        h.terms.push_back({i, v});
    h.entries.push_back({e.slot, static_cast<int>(h.terms.size())});
  }
  return h;
}

}  // namespace hamilton
