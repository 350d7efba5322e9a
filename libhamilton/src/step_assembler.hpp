#pragma once
// The step equations of Hamilton's law, assembled component by component
// (internal header; docs/theory.md, step equations):
//
//   (D)  (2/h^2) M (dq - h v1) + dV(q1, q2) - Q(qm, vm, tm) + Gd(q1, q2)^T lm = 0
//   (C)  g(q2, t2) = 0   or   g(qm, tm) = 0     (ConstraintPlacement)
//
// scaled by h^2/2, at unknowns y = (dq, mu), dq = q2 - q1, mu = (h^2/2) lm,
// one entry of mu per constraint row that takes part (dropped redundant rows
// have none). The assembler owns what every scheme of these equations needs:
// the Newton matrix's sparsity pattern (structural zeros left out), the slots
// each component's local blocks scatter into, and the per-component
// evaluation; the constant Hessians of quadratic constraints are formed once.
// The endpoint and midpoint schemes drive it through Newton; a step on other
// unknowns can evaluate it at any (q1, v1, q2, mu, t1, h) and map the result.
//
// Use: construct, build a JacobianMatrix of size() on pattern() (and blocks()
// for block storage), bind() it once; then per step set_step(), and
// evaluate() as often as needed (it is the NewtonProblem a NewtonSolver
// solves, with the increment floor of these unknowns). Nothing after bind()
// allocates.

#include <optional>
#include <utility>
#include <vector>

#include "hamilton/constraint_placement.hpp"
#include "hamilton/coulomb_friction.hpp"
#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/prefetch.hpp"
#include "hamilton/system.hpp"
#include "structural_pattern.hpp"

namespace hamilton {

class StepAssembler final : public NewtonProblem {
 public:
  /// active[r]: global constraint row r takes part (false: a dropped redundant
  /// row, no unknown, no equation). `system` must outlive the assembler.
  StepAssembler(const System& system, ConstraintPlacement placement,
                const std::vector<bool>& active);
  // Not copyable: bind() and set_step() keep views into its own q2 (a copy's
  // would point at the original's).
  StepAssembler(const StepAssembler&) = delete;
  StepAssembler& operator=(const StepAssembler&) = delete;

  /// Unknowns: n coordinates' dq, then one mu per active row.
  int size() const { return size_; }
  /// Position in y of global constraint row r, or -1 when it is not active.
  int y_row(int r) const { return y_row_[static_cast<std::size_t>(r)]; }
  /// Unilateral row r (System::unilateral_constraints(), global row m + r)
  /// takes part as g_r = 0 (active) or as mu_r = 0 (inactive, the default);
  /// each always has an unknown and a diagonal entry, so the pattern is fixed.
  void set_unilateral_active(int r, bool active) {
    set_unilateral_mode(r, active ? UnilateralMode::Active : UnilateralMode::Inactive);
  }
  bool unilateral_active(int r) const { return mode(r) != UnilateralMode::Inactive; }
  /// The four modes of coulomb_friction.hpp (Held and Sliding: a frictional
  /// contact's tangential rows).
  void set_unilateral_mode(int r, UnilateralMode mode) {
    mode_[static_cast<std::size_t>(r)] = mode;
  }
  UnilateralMode mode(int r) const { return mode_[static_cast<std::size_t>(r)]; }
  /// The global constraint row of unknown y_index (m + r for unilateral row
  /// r), or -1 (a coordinate).
  int constraint_row(int y_index) const;
  /// The largest diagonal mass entry (the scale of mu per unit of dq).
  double mass_scale() const { return mass_scale_; }

  /// The (row, column) entries the Newton matrix may hold; before the matrix exists.
  std::vector<std::pair<int, int>> pattern() const;
  /// The block of each unknown (unknown_blocks.hpp), for Storage::Block.
  std::vector<int> blocks() const;
  /// Finds every component's slots in J (built on pattern()); once.
  void bind(const JacobianMatrix& J);

  /// The step from (t1, q1, v1) with step h; q1 and v1 are read, not copied,
  /// and must stay alive and unchanged while evaluate() is called.
  void set_step(double t1, double h, const Vector& q1, const Vector& v1);
  /// R: residual at y; S: the magnitude of each row's terms (|R_i| <= S_i, for
  /// Newton's row-scaled test); with J (the bound matrix), adds dR/dy to
  /// J->values(), which the caller zeroes first.
  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override;
  /// Increments of dq below the step's and the positions' round-off, and of
  /// mu below what that round-off gives, count as zero.
  void increment_floor(const Vector& y, Vector& floor) override;

 private:
  static void scatter_add(const std::vector<int>& dofs, const Eigen::Map<Vector>& local,
                          double scale, Vector& R, Vector& S);
  std::vector<int> y_rows(int first_row, int count) const;

  struct BodyWork {
    const Body* body;
    BlockSlots slots;          // the mass block's non-zeros
    std::vector<double> mass;  // M at each of them
    bool diagonal = false;     // one entry per row, on the diagonal (a particle)
    void prefetch() const {
      hamilton::prefetch(slots.entries);
      hamilton::prefetch(mass);
    }
  };
  // A component's local part of a global vector: a view where its dofs()
  // are one run (Element::contiguous_start(); a single body's, no copy),
  // else gathered into `buffer`.
  static VectorView local_part(const Element& e, const Vector& global, std::vector<double>& buffer);
  // A contiguous component's views of q1 and q2, made once (q2_: at bind();
  // q1: when the step's q1 moves) instead of per evaluation, where each
  // view's construction and destruction cost as much as a particle's
  // arithmetic; empty for gathered components.
  struct LocalViews {
    std::optional<VectorView> q1, q2;
  };
  struct PotentialWork {
    const Potential* p;
    BlockSlots slots;
    bool zero_hessian;  // p->has_zero_hessian(), asked once
    LocalViews views{};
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
    std::vector<double> a, b, c, d, e, f;  // local vectors
    std::vector<double> rows, rows2;       // rows x local blocks
    std::vector<double> square, square2;
    static void reserve(std::vector<double>& v, int size) {
      if (static_cast<int>(v.size()) < size) v.resize(static_cast<std::size_t>(size));
    }
    void reserve_vectors(int size) {
      for (auto* v : {&a, &b, &c, &d, &e, &f}) reserve(*v, size);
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
  static ConstantHessian constant_hessian_terms(const Constraint& con, const BlockSlots& slots);

  struct ConstraintWork {
    const Constraint* c;
    int rows;                 // c->rows(), asked once (as below: no virtual call per evaluation)
    bool constant;            // c->has_constant_hessian()
    std::vector<int> y_rows;  // position in y of each row, -1 if dropped
    BlockSlots GdT_slots, G_slots, H_slots;
    ConstantHessian constant_hessian;    // has_constant_hessian(): used instead of H
    int unilateral;                      // its first unilateral row, or -1 (bilateral)
    std::vector<double> constant_terms;  // each row's Constraint::constant_terms()
    std::vector<int> diagonal_slots;     // unilateral: each row's (mu, mu) entry
    double friction = 0.0;               // Coulomb's mu: rows [gap, t_1, t_2]
    int friction_slots[2] = {-1, -1};    // (t_k, gap) entries of the sliding law
    LocalViews views{};
    void prefetch() const {  // what evaluate() reads of it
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
  const double* q1_views_of_ = nullptr;  // the q1 data the components' q1 views show
  // The view of `global` for a contiguous element (else nothing).
  static void make_view(const Element& e, const Vector& global, std::optional<VectorView>& view);
  Vector q2_, qm_, vm_;
  std::vector<BodyWork> bodies_;
  std::vector<PotentialWork> potentials_;
  std::vector<ForceWork> forces_;
  std::vector<ConstraintWork> constraints_;
  Scratch scratch_;
  // A constraint and its first global row: bilateral r, or m + unilateral row.
  struct RowBlock {
    const Constraint* c;
    int first_row;
    int unilateral;  // its first unilateral row, or -1
  };
  std::vector<RowBlock> all_;
  std::vector<int> y_row_;
  std::vector<UnilateralMode> mode_;  // per unilateral row
  // The tangential rows' residuals and Jacobian rows (held or sliding);
  // rows: the constraint's rows, R/S/G as in evaluate().
  void friction_rows(const ConstraintWork& cw, const VectorView& q1l, const VectorView& q2l,
                     const VectorView& g, const VectorView& mu, double* values, MatrixOut G,
                     Vector& R, Vector& S);
  int size_ = 0;
  // Structural zeros of the blocks, left out of the matrix.
  std::vector<BlockMask> mass_masks_;
  std::vector<ConstraintPattern> constraint_patterns_;
};

}  // namespace hamilton
