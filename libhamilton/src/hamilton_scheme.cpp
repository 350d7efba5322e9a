#include "hamilton/hamilton_scheme.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/prefetch.hpp"
#include "saddle_point_system.hpp"
#include "structural_pattern.hpp"
#include "unknown_blocks.hpp"

namespace hamilton {

// The step equations for given (t1, q1, v1, h), evaluated component by
// component into preallocated buffers: nothing here allocates.
class HamiltonScheme::Problem final : public NewtonProblem {
 public:
  // active[r]: global constraint row r takes part (not a dropped redundant row).
  // Unilateral rows (System::unilateral_constraints()) follow the bilateral
  // ones as rows m_ + r; each always has an unknown, and while inactive its
  // equation is mu = 0 instead of g = 0 (a diagonal entry the pattern holds),
  // so switching it keeps the pattern fixed.
  Problem(const System& system, ConstraintPlacement placement, const std::vector<bool>& active)
      : sys_(system),
        placement_(placement),
        n_(system.coordinate_count()),
        m_(system.constraint_count()),
        q2_(n_),
        qm_(n_),
        vm_(n_),
        y_row_(static_cast<std::size_t>(m_ + system.unilateral_row_count()), -1),
        inactive_(static_cast<std::size_t>(system.unilateral_row_count()), 1) {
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
    for (const RowBlock& rb : all_) constraint_patterns_.push_back(constraint_pattern(*rb.c));
  }

  // Unilateral row r takes part as g_r = 0 (active) or as mu_r = 0.
  void set_unilateral_active(int r, bool active) {
    inactive_[static_cast<std::size_t>(r)] = active ? 0 : 1;
  }
  bool unilateral_active(int r) const { return inactive_[static_cast<std::size_t>(r)] == 0; }

  // Declares the pattern; called once before the matrix exists.
  std::vector<std::pair<int, int>> pattern() const {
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
      if (all_[c].unilateral >= 0)
        for (int yr : rows) e.emplace_back(yr, yr);  // mu = 0 while inactive
    }
    return e;
  }

  // The block of each unknown (unknown_blocks.hpp); a unilateral row's
  // multiplier is a block of its own.
  std::vector<int> blocks() const {
    std::vector<int> b = unknown_blocks(sys_, y_row_, size_);
    int next = 0;
    for (int x : b) next = std::max(next, x + 1);
    for (int& x : b)
      if (x < 0) x = next++;
    return b;
  }

  void bind(const JacobianMatrix& J) {
    bodies_.clear();
    for (std::size_t i = 0; i < sys_.bodies().size(); ++i) {
      const Body* b = sys_.bodies()[i].get();
      auto idx = index_range(b->offset(), b->coordinate_count());
      BodyWork w{b, make_block_slots(J, idx, idx, mass_masks_[i]), {}};
      for (const BlockSlots::Entry& e : w.slots.entries)
        w.mass.push_back(b->mass_matrix()(e.i, e.j));
      bodies_.push_back(std::move(w));
    }
    potentials_.clear();
    for (const auto& p : sys_.potentials()) {
      const int k = p->local_size();
      scratch_.reserve_vectors(k);
      PotentialWork w{p.get(), {}};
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
                              rows,
                              make_block_slots(J, con.dofs(), rows, transposed_mask(cp.G, r, k)),
                              make_block_slots(J, rows, con.dofs(), cp.G),
                              make_block_slots(J, con.dofs(), con.dofs(), cp.H),
                              {},
                              all_[c].unilateral,
                              {}});
      if (all_[c].unilateral >= 0)
        for (int yr : rows) constraints_.back().diagonal_slots.push_back(J.slot(yr, yr));
      if (con.has_constant_hessian())
        constraints_.back().constant_hessian =
            constant_hessian_terms(con, constraints_.back().H_slots);
    }
  }

  void set_step(double t1, double h, const Vector& q1, const Vector& v1) {
    t1_ = t1;
    h_ = h;
    q1_ = &q1;
    v1_ = &v1;
  }

  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override {
    const Vector& q1 = *q1_;
    const Vector& v1 = *v1_;
    const double h = h_;
    const double c = 0.5 * h * h;  // the rows are (h^2/2) times the force balance
    const double tm = t1_ + 0.5 * h;
    const double t2 = t1_ + h;
    const auto dq = y.head(n_);
    q2_ = q1 + dq;
    if (!forces_.empty()) {  // only forces are evaluated at the midpoint state
      qm_ = q1 + 0.5 * dq;
      vm_ = dq / h;
    }
    R.setZero();
    S.setZero();
    double* values = J ? J->values() : nullptr;

    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const BodyWork& bw = bodies_[b];
      if (b + 1 < bodies_.size()) bodies_[b + 1].prefetch();
      // M (dq - h v1) over the mass block's non-zeros (row-major, as the
      // slots list them): a rigid body's 12 of 144.
      const int o = bw.body->offset();
      const auto& entries = bw.slots.entries;
      std::size_t e = 0;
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
      auto q1l = w.vector(w.a, k), q2l = w.vector(w.b, k), dV = w.vector(w.c, k);
      gather(*pw.p, q1, q1l);
      gather(*pw.p, q2_, q2l);
      pw.p->discrete_gradient(q1l, q2l, dV);
      scatter_add(pw.p->dofs(), dV, c, R, S);
      if (values && !pw.p->has_zero_hessian()) {
        auto H = w.matrix(w.square, k, k);
        pw.p->discrete_gradient_derivative(q1l, q2l, H);
        pw.slots.add(values, H, c);
      }
    }

    for (const auto& fw : forces_) {
      const int k = fw.f->local_size();
      auto qml = w.vector(w.a, k), vml = w.vector(w.b, k), Q = w.vector(w.c, k);
      gather(*fw.f, qm_, qml);
      gather(*fw.f, vm_, vml);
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
      const int r = con.rows();
      const int k = con.local_size();
      auto q1l = w.vector(w.a, k), q2l = w.vector(w.b, k), qml = w.vector(w.c, k);
      auto mu = w.vector(w.d, r), g = w.vector(w.e, r);
      auto Gd = w.matrix(w.rows, r, k), G = w.matrix(w.rows2, r, k);
      gather(con, q1, q1l);
      gather(con, q2_, q2l);
      for (int i = 0; i < r; ++i) {
        const int yr = cw.y_rows[static_cast<std::size_t>(i)];
        mu[i] = yr >= 0 ? y[yr] : 0.0;
      }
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
        if (cw.unilateral >= 0 && inactive_[static_cast<std::size_t>(cw.unilateral + i)]) {
          R[yr] = mu[i];  // an inactive unilateral row: lambda = 0
          S[yr] = std::abs(mu[i]);
          G.row(i).setZero();
          if (values) values[cw.diagonal_slots[static_cast<std::size_t>(i)]] += 1.0;
          continue;
        }
        R[yr] = g[i];
        double s = std::abs(g[i]);
        for (Index j = 0; j < k; ++j) s += std::abs(G(i, j) * qc[j]);
        S[yr] = s;
      }
      if (values) {
        cw.GdT_slots.add_transposed(values, Gd, 1.0);
        cw.G_slots.add(values, G, end ? 1.0 : 0.5);
        if (con.has_constant_hessian()) {
          cw.constant_hessian.add(values, mu);
        } else {
          auto H = w.matrix(w.square, k, k);
          con.discrete_gradient_derivative(q1l, q2l, tm, mu, H);
          cw.H_slots.add(values, H, 1.0);
        }
      }
    }
  }

  void increment_floor(const Vector& y, Vector& floor) override {
    // Increments are judged against the step itself, and against the
    // round-off of positions: q2 = q1 + dq cannot resolve |dq| changes below
    // eps |q1|, and mu (~ M dq) inherits that absolute noise.
    const double q_scale = q1_->cwiseAbs().maxCoeff();
    const double dq_scale = y.head(n_).cwiseAbs().maxCoeff();
    const double tiny = std::numeric_limits<double>::min();
    floor.head(n_).setConstant(1e-6 * dq_scale + 1e-5 * q_scale + tiny);
    const Index m = size_ - n_;  // multipliers of the rows kept
    if (m > 0) {
      const double mu_scale = y.tail(m).cwiseAbs().maxCoeff();
      floor.tail(m).setConstant(1e-6 * mu_scale + 1e-5 * mass_scale_ * q_scale + tiny);
    }
  }

  int size() const { return size_; }
  // Position in y of global constraint row r, or -1 when dropped.
  int y_row(int r) const { return y_row_[static_cast<std::size_t>(r)]; }

 private:
  static void scatter_add(const std::vector<int>& dofs, const VectorView& local, double scale,
                          Vector& R, Vector& S) {
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      const double x = scale * local[static_cast<Index>(k)];
      R[dofs[k]] += x;
      S[dofs[k]] += std::abs(x);
    }
  }

  struct BodyWork {
    const Body* body;
    BlockSlots slots;          // the mass block's non-zeros
    std::vector<double> mass;  // M at each of them
    void prefetch() const {
      hamilton::prefetch(slots.entries);
      hamilton::prefetch(mass);
    }
  };
  struct PotentialWork {
    const Potential* p;
    BlockSlots slots;
  };
  struct ForceWork {
    const Force* f;
    BlockSlots slots;
  };
  // The local vectors and blocks of one component's evaluation, shared by
  // every component in turn and sized for the largest: they stay in L1. One
  // set per component (a joint's ~2 kB, spread over the heap) was written
  // cold on every iteration of a long chain, its largest cost growing with N.
  struct Scratch {
    std::vector<double> a, b, c, d, e;  // local vectors
    std::vector<double> rows, rows2;    // rows x local blocks
    std::vector<double> square, square2;
    static void reserve(std::vector<double>& v, int size) {
      if (static_cast<int>(v.size()) < size) v.resize(static_cast<std::size_t>(size));
    }
    void reserve_vectors(int size) {
      for (auto* v : {&a, &b, &c, &d, &e}) reserve(*v, size);
    }
    void reserve_rows(int size) {
      reserve(rows, size);
      reserve(rows2, size);
    }
    void reserve_square(int k) {
      reserve(square, k * k);
      reserve(square2, k * k);
    }
    static Eigen::Map<Vector> vector(std::vector<double>& v, int size) { return {v.data(), size}; }
    static Eigen::Map<Matrix> matrix(std::vector<double>& v, int rows, int cols) {
      return {v.data(), rows, cols};
    }
  };
  std::vector<int> y_rows(int first_row, int count) const {
    std::vector<int> v(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) v[static_cast<std::size_t>(i)] = y_row(first_row + i);
    return v;
  }

  // d/d dq of Gd^T mu for a constraint whose Hessians are constant
  // (Constraint::has_constant_hessian()): half of sum_r mu_r d2g_r/dq2, per
  // matrix entry, from the rows' non-zero Hessian terms. Sums in row order as
  // hessian_contract() does, so the values are the dense path's bit for bit.
  struct ConstantHessian {
    struct Term {
      int row;
      double value;  // d2g_row/dq2 at the entry
    };
    struct Entry {
      int slot;
      int terms_end;  // this entry's terms end here (they start where the last one's end)
    };
    std::vector<Entry> entries;
    std::vector<Term> terms;
    void add(double* values, const VectorView& mu) const {
      std::size_t t = 0;
      for (const Entry& e : entries) {
        double sum = 0.0;
        for (; t < static_cast<std::size_t>(e.terms_end); ++t)
          sum += mu[terms[t].row] * terms[t].value;
        values[e.slot] += 0.5 * sum;
      }
    }
  };

  // The constant Hessian of each row, formed once, at the entries the matrix holds.
  static ConstantHessian constant_hessian_terms(const Constraint& con, const BlockSlots& slots) {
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

  struct ConstraintWork {
    const Constraint* c;
    std::vector<int> y_rows;  // position in y of each row, -1 if dropped
    BlockSlots GdT_slots, G_slots, H_slots;
    ConstantHessian constant_hessian;  // has_constant_hessian(): used instead of H
    int unilateral;                    // first unilateral row, or -1 (bilateral)
    std::vector<int> diagonal_slots;   // unilateral: each row's (mu, mu) entry
    void prefetch() const {            // what evaluate() reads of it
      hamilton::prefetch(y_rows);
      hamilton::prefetch(c->dofs());
      hamilton::prefetch(GdT_slots.entries);
      hamilton::prefetch(G_slots.entries);
      hamilton::prefetch(constant_hessian.entries);  // empty unless constant
      hamilton::prefetch(constant_hessian.terms);
      c->prefetch_data();
    }
  };

  const System& sys_;
  ConstraintPlacement placement_;
  int n_, m_;
  double mass_scale_ = 0.0;  // largest diagonal mass entry
  double t1_ = 0.0, h_ = 0.0;
  const Vector* q1_ = nullptr;
  const Vector* v1_ = nullptr;
  Vector q2_, qm_, vm_;
  std::vector<BodyWork> bodies_;
  std::vector<PotentialWork> potentials_;
  std::vector<ForceWork> forces_;
  std::vector<ConstraintWork> constraints_;
  Scratch scratch_;
  // A constraint and its first row: bilateral r, or m_ + unilateral row.
  struct RowBlock {
    const Constraint* c;
    int first_row;
    int unilateral;  // its first unilateral row, or -1
  };
  std::vector<RowBlock> all_;
  std::vector<int> y_row_;
  std::vector<char> inactive_;  // per unilateral row
  int size_ = 0;
  // Structural zeros of the blocks, left out of the matrix.
  std::vector<BlockMask> mass_masks_;
  std::vector<ConstraintPattern> constraint_patterns_;
};

HamiltonScheme::HamiltonScheme(const System& system, HamiltonOptions options)
    : system_(system), options_(options) {
  if (!system.finalized()) throw std::logic_error("HamiltonScheme: System not finalized");
}

HamiltonScheme::~HamiltonScheme() = default;

std::string_view HamiltonScheme::name() const {
  return options_.placement == ConstraintPlacement::EndPoint ? "endpoint" : "midpoint";
}

std::string HamiltonScheme::description() const {
  std::string d = std::string("Hamilton's law direct solution, constraints at step ") +
                  (options_.placement == ConstraintPlacement::EndPoint ? "ends" : "midpoints");
  if (J_) d += std::string(", ") + to_string(J_->storage());
  if (!redundancy_.dependent_rows.empty())
    d += ", " + std::to_string(redundancy_.dependent_rows.size()) + " redundant rows dropped";
  return d;
}

Storage HamiltonScheme::storage() const {
  if (!J_) throw std::logic_error("HamiltonScheme::storage(): call initialize() first");
  return J_->storage();
}

long HamiltonScheme::newton_matrix_entries() const {
  if (!J_)
    throw std::logic_error("HamiltonScheme::newton_matrix_entries(): call initialize() first");
  return J_->stored_entries();
}

void HamiltonScheme::initialize(const State& s0) {
  const int m = system_.constraint_count();
  // Dependent rows are found at the initial state and dropped for the run
  // (valid while the rank does not change); the pattern is built once here.
  redundancy_ =
      options_.drop_redundant_rows ? find_redundant_rows(system_, s0) : RedundancyReport{};
  std::vector<bool> active(static_cast<std::size_t>(m), true);
  for (int r : redundancy_.dependent_rows) active[static_cast<std::size_t>(r)] = false;
  log_dropped_rows(std::string(name()).c_str(), redundancy_, m);
  problem_ = std::make_unique<Problem>(system_, options_.placement, active);
  const int size = problem_->size();
  const Storage storage = choose_storage(options_.newton.linear_solver, size, options_.dense_limit);
  J_ = std::make_unique<JacobianMatrix>(
      size, problem_->pattern(), storage,
      storage == Storage::Block ? problem_->blocks() : std::vector<int>{});
  J_->set_refinement(false);  // Newton iterates on the step's true residual
  problem_->bind(*J_);
  newton_.reset_profile();
  y_ = Vector::Zero(size);
  state_ = s0;
  index1_accelerations(system_, state_, accel_, state_.lambda);
  unilateral_lambda_ = Vector::Zero(system_.unilateral_row_count());
  steps_ = 0;
}

void HamiltonScheme::set_unilateral_active(int row, bool active) {
  if (!problem_) throw std::logic_error("HamiltonScheme: call initialize() first");
  problem_->set_unilateral_active(row, active);
  if (!active) unilateral_lambda_[row] = 0.0;
}

bool HamiltonScheme::unilateral_active(int row) const {
  if (!problem_) throw std::logic_error("HamiltonScheme: call initialize() first");
  return problem_->unilateral_active(row);
}

StepReport HamiltonScheme::advance(double h) {
  if (!problem_) throw std::logic_error("HamiltonScheme::advance(): call initialize() first");
  const int n = system_.coordinate_count();
  const int m = system_.constraint_count();
  // Predictor: a Taylor step with the last acceleration; the last multipliers.
  y_.head(n) = h * state_.v + (0.5 * h * h) * accel_;
  for (int r = 0; r < m; ++r)
    if (const int yr = problem_->y_row(r); yr >= 0) y_[yr] = (0.5 * h * h) * state_.lambda[r];
  for (Index r = 0; r < unilateral_lambda_.size(); ++r)
    y_[problem_->y_row(m + static_cast<int>(r))] = (0.5 * h * h) * unilateral_lambda_[r];
  problem_->set_step(state_.t, h, state_.q, state_.v);
  const NewtonResult nr = newton_.solve(*problem_, *J_, y_, options_.newton);
  StepReport report;
  report.newton_iterations = nr.iterations;
  if (nr.status != NewtonStatus::Converged) {
    switch (nr.status) {
      case NewtonStatus::NotConverged: report.status = StepStatus::NotConverged; break;
      case NewtonStatus::Diverged: report.status = StepStatus::Diverged; break;
      case NewtonStatus::Singular: report.status = StepStatus::Singular; break;
      default: report.status = StepStatus::NonFinite; break;
    }
    report.reason = to_string(nr.status);
    report.worst_residual = nr.residual;
    if (nr.worst_row >= 0) {
      const int row = nr.worst_row < n ? -1 : constraint_row(nr.worst_row);
      report.worst = nr.worst_row < n ? system_.coordinate_origin(nr.worst_row)
                     : row < m        ? system_.constraint_origin(row)
                                      : system_.unilateral_origin(row - m);
    }
    return report;
  }
  const auto dq = y_.head(n);
  for (Index i = 0; i < n; ++i) {
    const double v2 = 2.0 * dq[i] / h - state_.v[i];
    accel_[i] = (v2 - state_.v[i]) / h;
    state_.v[i] = v2;
  }
  state_.q += dq;
  for (int r = 0; r < m; ++r) {
    const int yr = problem_->y_row(r);
    state_.lambda[r] = yr >= 0 ? (2.0 / (h * h)) * y_[yr] : 0.0;
  }
  for (Index r = 0; r < unilateral_lambda_.size(); ++r)
    unilateral_lambda_[r] = (2.0 / (h * h)) * y_[problem_->y_row(m + static_cast<int>(r))];
  state_.t += h;
  ++steps_;
  return report;
}

void HamiltonScheme::save(Checkpoint& c) const {
  c.state = state_;
  c.accel = accel_;
  c.unilateral_lambda = unilateral_lambda_;
  c.steps = steps_;
}

void HamiltonScheme::restore(const Checkpoint& c) {
  state_ = c.state;
  accel_ = c.accel;
  unilateral_lambda_ = c.unilateral_lambda;
  steps_ = c.steps;
}

int HamiltonScheme::constraint_row(int y_index) const {
  for (int r = 0; r < system_.constraint_count() + system_.unilateral_row_count(); ++r)
    if (problem_->y_row(r) == y_index) return r;
  return -1;
}

int HamiltonScheme::unknown_count() const {
  if (!problem_) throw std::logic_error("HamiltonScheme: call initialize() first");
  return problem_->size();
}

void HamiltonScheme::step_equations(const State& s1, double h, const Vector& y, Vector& R,
                                    Matrix* J) {
  if (!problem_) throw std::logic_error("HamiltonScheme::step_equations(): initialize() first");
  Vector S(y.size());
  R.resize(y.size());
  problem_->set_step(s1.t, h, s1.q, s1.v);
  J_->set_zero();
  problem_->evaluate(y, R, S, J ? J_.get() : nullptr);
  if (J) *J = J_->to_dense();
}

void index1_accelerations(const System& system, const State& s, Vector& a, Vector& lambda) {
  const int n = system.coordinate_count();
  const int m = system.constraint_count();
  a.resize(n);
  lambda.resize(m);
  Vector f(n), bias(m);
  system.applied_force(s.q, s.v, s.t, f);
  system.acceleration_bias(s.q, s.v, s.t, bias);
  // Redundant loop rows are left out (their multipliers zero): the matrix stays regular.
  std::vector<bool> active(static_cast<std::size_t>(m), true);
  for (int r : find_redundant_rows(system, s).dependent_rows)
    active[static_cast<std::size_t>(r)] = false;
  SaddlePointSystem kkt(system, active);
  kkt.set_configuration(s.q, s.t);
  if (kkt.factorize() != FactorStatus::Ok) {
    // Only a starting guess for the step's Newton: rest is a safe one.
    logger()->warn("the index-1 system is singular at t = {} s: starting from zero acceleration",
                   s.t);
    a.setZero();
    lambda.setZero();
    return;
  }
  kkt.solve(f, -bias, a, lambda);
}

}  // namespace hamilton
