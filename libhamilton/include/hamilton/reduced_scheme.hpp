#pragma once
// The endpoint step in reduced unknowns: the discrete null-space method with
// nodal reparametrization (docs/theory.md, "Reduced unknowns"; Betsch and
// Leyendecker 2005/2006). The same discrete equations as HamiltonScheme's
// endpoint step,
//
//   R_D(q2) + Gd_E^T mu_E + Gd_C^T mu_C = 0,   g_E(q2) = 0,   g_C(q2) = 0,
//
// (R_D = M (dq - h v1) + (h^2/2)(dV - Qm)) with the rows split into the
// eliminated ones E (every body's own rows and the joints of a spanning
// tree) and the cut ones C (loop closures, rows that are not a tree edge).
// The momentum rows are premultiplied by P(qm)^T, P the null-space matrix of
// G_E at the midpoint: P^T Gd_E^T = 0 exactly (quadratic rows have
// Gd = G(qm); a joint with other rows, the screw, supplies the null space of
// its discrete gradient), so
// mu_E drops out; q2 is reparametrized by the bodies' rigid motions and the
// joints' own increments, so g_E(q2) = 0 holds by construction. Unknowns:
// the tree's increments and mu_C. mu_E is recovered after the step, by least
// squares from the momentum rows, only when multipliers are asked for.
//
// Newton updates q2 by the reparametrization from its current value (the
// increments are those from the iterate), with the tangent P(q2) exact; the
// dP(qm)/dq2 terms are left out of the Jacobian by default
// (ReducedOptions::exact_jacobian; docs/performance.md measures both).

#include <Eigen/Cholesky>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hamilton/endpoint_step.hpp"
#include "hamilton/energy_account.hpp"
#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/scheme.hpp"
#include "hamilton/stage_corrections.hpp"

namespace hamilton {

/// Options of the reduced endpoint step.
struct ReducedOptions {
  /// The per-step Newton solve (tolerances); its reuse_jacobian carries the
  /// factorization only to a step of the same size.
  NewtonOptions newton;
  /// Recover the eliminated rows' multipliers into State::lambda after each
  /// step (reactions); off: they stay zero, and only the cut rows' are set.
  bool recover_multipliers = true;
  /// The exact Jacobian (the eliminated rows' Hessians at the last
  /// multipliers, recovered every step, docs/theory.md); false (default)
  /// drops the dP/dq terms: more iterations, the same solution, and no
  /// recovery unless asked for, 1.1-2.6x faster per step (docs/performance.md).
  bool exact_jacobian = false;
  /// Without it, the exact Jacobian is switched on (until initialize())
  /// where a step's Newton solve converges only linearly: steps on fresh
  /// Jacobians shrinking the residual by less than this, three in a row
  /// (NewtonOptions::linear_rate); <= 0: never. The whipping chains at
  /// large steps need it (their joints' tensions, left out, weigh as much
  /// as the masses: a rate of 0.5, docs/stability.md); at the steps of the
  /// cheapest runs they stay below it.
  double exact_jacobian_rate = 0.2;
  /// Newton's polish left out where the converged step already leaves the
  /// residual at one eps (NewtonOptions::skip_settled_polish): one residual
  /// evaluation fewer on most steps, the invariants at round-off either way
  /// (docs/performance.md).
  bool skip_settled_polish = true;
  /// Newton's polish taken to the residual's round-off floor
  /// (NewtonOptions::polish_to_floor) on trees of `floor_polish_minimum`
  /// tree increments and more: a row near the root sums the terms of every
  /// body below it, so the work a residual of one eps of those terms does
  /// grows with the depth (1e-14 to 7e-14 J per step on the 10-rod chain,
  /// 1.3e-12 J on the 50-rod one). Without the dP/dq terms the last steps
  /// contract the residual by only 0.01-0.2 on the whipping 50-rod chain,
  /// and the single polish left it at up to several eps of those sums,
  /// whose work walked its energy to 5e-12 (docs/accuracy-cost.md).
  bool polish_to_floor = true;
  int floor_polish_minimum = 20;
  /// Newton's factorization kept for the next step of the same size while
  /// the kept matrix's first step shrinks the residual as a fresh matrix's
  /// does (by ReducedScheme::kCarriedRate); the first that does not is
  /// refreshed there and ends the carrying (until initialize()).
  /// Pays where a Jacobian costs more than the chord steps it spares (S1:
  /// no Jacobian per step; docs/performance.md).
  bool carry_factorization = true;
  /// Newton's matrix and the null-space products along the tree, in
  /// O(bodies) (docs/theory.md): from `recursive_minimum` tree increments on;
  /// below, or with `recursive` false, formed densely (a small tree's dense
  /// LU is cheaper, docs/performance.md).
  bool recursive = true;
  int recursive_minimum = 10;
  /// The tree's border (cut rows kept, and six per body coupled to a body
  /// not its parent or child) above which the dense path serves instead.
  int recursive_border_limit = 36;
  /// In a composed step, correct the predictor by its errors at the same
  /// sub-step of the last composed steps (stage_corrections.hpp): 3-25%
  /// fewer Newton iterations on the double pendulum's, four-bar's and UR5's
  /// composed runs (docs/accuracy-cost.md, the predictors). Not where Newton
  /// polishes to the floor (`polish_to_floor` trees): there the 50-rod
  /// chain's orders 6 and 8 at dt 0.00125 drifted to 3e-12 of E_s with them.
  bool stage_corrections = true;
};

/// Why the reduced step does not apply to `system` (empty when it does):
/// a body that cannot move rigidly (no MovableBody piece) or a non-quadratic
/// eliminated row.
std::string reduced_not_applicable(const System& system);

/// Whether the reduced step on `system` would run along the tree (its
/// Newton matrix factorized in O(bodies), tree_recursion.hpp): it applies,
/// `options.recursive`, at least `recursive_minimum` tree increments and a
/// border within `recursive_border_limit`.
bool reduced_runs_along_tree(const System& system, const ReducedOptions& options);

/// The endpoint step on the reduced unknowns (tree increments, cut
/// multipliers). Its name is "endpoint" (the same step); its description
/// contains "reduced".
class ReducedScheme final : public EndpointStep {
 public:
  /// The contraction a carried factorization's first chord step must reach:
  /// a fresh matrix's first step from the predictor measured 1.3e-4 (the
  /// 10-rod chain) to 2e-9 (the UR5); a carried one slower than this needs
  /// more chord steps than the Jacobian it spares costs (docs/performance.md).
  static constexpr double kCarriedRate = 1e-4;
  /// ReducedOptions::polish_to_floor: the residual a polish may leave, in
  /// eps of the rows' term sizes (NewtonOptions::floor_fraction). Measured
  /// on the 50-rod chain: 1/16 keeps every run of its study below 1e-12 of
  /// E_s (docs/accuracy-cost.md); one eps left up to 1.5e-12.
  static constexpr double kFloorFraction = 1.0 / 16;

  /// `system` must outlive the scheme; throws ModelError when
  /// reduced_not_applicable() says why.
  ReducedScheme(const System& system, ReducedOptions options);
  ~ReducedScheme() override;

  std::string_view name() const override { return "endpoint"; }
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override { return steps_; }
  const EnergyAccount* energy_account() const override { return &account_; }
  /// For composed and adaptive steps (endpoint_step.hpp; `carried` holds the
  /// eliminated rows' multipliers, the exact Jacobian's estimate).
  void save(StepCheckpoint& c) const override;
  void restore(const StepCheckpoint& c) override;
  void set_time(double t) override { state_.t = t; }
  void set_stage(int stage, int stages) override;

  /// Unknowns per step: tree increments plus the cut rows kept (after initialize()).
  int unknown_count() const;
  /// Tree increments (after initialize()).
  int tree_unknown_count() const;
  /// Cut rows kept with multipliers (after initialize()).
  int cut_row_count() const;
  /// Newton's matrix is factorized along the tree (after initialize()).
  bool along_tree() const { return tree_; }
  /// Newton's matrix at the step from the current state to the increments u
  /// and cut multipliers (scaled as the unknowns, (h^2/2) lambda), dense,
  /// with its residual, for tests (after initialize(); moves no state).
  void newton_matrix(double h, const Vector& y, Matrix& J, Vector& R);
  /// Newton's work since initialize().
  const NewtonProfile& newton_profile() const { return newton_.profile(); }
  /// Turns the recovery of the eliminated multipliers on or off.
  void set_recover_multipliers(bool on) { options_.recover_multipliers = on; }

  /// The plan's null-space matrix P(q) (n x tree unknowns) at global q, for
  /// tests: G_E(q) P(q) = 0 at any q (after initialize()).
  void null_space_matrix(const Vector& q, Matrix& P) const;
  /// The step's null-space matrix between step ends q1 and q2, for tests:
  /// Gd_E(q1, q2) P = 0 (null_space_matrix() at the midpoint where every
  /// eliminated row is quadratic).
  void discrete_null_space_matrix(const Vector& q1, const Vector& q2, Matrix& P) const;
  /// Updates q by the tree increments u from q (the reparametrization), for tests.
  void reparametrize(const Vector& q, const Vector& u, Vector& out) const;
  /// The eliminated rows' global indices (after initialize()).
  const std::vector<int>& eliminated_rows() const;

 private:
  friend bool reduced_runs_along_tree(const System&, const ReducedOptions&);
  class Plan;
  class Problem;
  // The predictor's base configuration and Newton's start for a step of h.
  void predict(double h);
  // Newton polishes to the residual's floor (ReducedOptions::polish_to_floor).
  bool polishes_to_floor() const {
    return options_.polish_to_floor && plan_ &&
           tree_unknown_count() >= options_.floor_polish_minimum;
  }
  const System& system_;
  ReducedOptions options_;
  std::unique_ptr<Plan> plan_;
  std::unique_ptr<Problem> problem_;
  std::unique_ptr<JacobianMatrix> J_;
  NewtonSolver newton_{0};
  State state_;
  EnergyAccount account_;  // work of the non-conservative elements since initialize()
  StepWorkMeter meter_;
  Vector accel_, y_, rhs_, u_, q1_, v1_, no_unilateral_;
  IncrementHistory history_;  // the last steps' tree increments, for the predictor
  // The predictor's errors per sub-step of a composition, on (increments,
  // cut multipliers); the next step's sub-step (-1: none).
  StageCorrections corrections_;
  Vector guess_;
  int stage_ = -1;
  long steps_ = 0;
  bool tree_ = false;
  // The step size J_'s factorization was made for (kNoMatrix, equal to no
  // step size: none to keep).
  static constexpr double kNoMatrix = std::numeric_limits<double>::quiet_NaN();
  double matrix_h_ = kNoMatrix;
  bool carrying_ = false;  // ReducedOptions::carry_factorization, until a carried matrix fails
  // The predictor's least squares on the tangent.
  Matrix work_W_, work_T_, N_;
  Eigen::LDLT<Matrix> ldlt_;
};

}  // namespace hamilton
