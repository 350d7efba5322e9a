#pragma once
// The direct solution of Hamilton's law per step (docs/theory.md, step equations):
//
//   (D)  (2/h^2) M (dq - h v1) + dV(q1, q2) - Q(qm, vm, tm) + Gd(q1, q2)^T lm = 0
//   (C)  g(q2, t2) = 0            endpoint (default)
//        g(qm, tm) = 0            midpoint (the paper's strict derivation)
//
// with dq = q2 - q1, qm = q1 + dq/2, vm = dq/h, v2 = 2 dq/h - v1. Unknowns are
// y = (dq, mu) with mu = (h^2/2) lm; scaling the multiplier that way makes the
// Newton matrix [M + (h^2/2) K, Gd^T; G, 0] independent of h in size.
// The endpoint variant conserves the discrete energy exactly (section 3).
// The Newton matrix and its pattern are built in initialize(), after the
// redundant constraint rows at the initial state are found and left out.

#include <memory>
#include <vector>

#include "hamilton/constraint_placement.hpp"
#include "hamilton/coulomb_friction.hpp"
#include "hamilton/endpoint_step.hpp"
#include "hamilton/energy_account.hpp"
#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/stage_corrections.hpp"
#include "hamilton/step_means.hpp"

namespace hamilton {

/// Options of the Hamilton's-law direct solution.
struct HamiltonOptions {
  ConstraintPlacement placement = ConstraintPlacement::EndPoint;  ///< `endpoint` or `midpoint`
  NewtonOptions newton;                  ///< the per-step Newton solve (tolerances, linear solver)
  int dense_limit = kDefaultDenseLimit;  ///< unknowns at or below: dense LU
  /// Find dependent constraint rows at initialize() and leave them out.
  bool drop_redundant_rows = true;
  /// In a composed step, correct the predictor by its errors at the same
  /// sub-step of the last composed steps (stage_corrections.hpp).
  bool stage_corrections = true;
  /// In a composed step's sub-steps, Newton's polish left out where the
  /// converged step already leaves the residual at one eps
  /// (NewtonOptions::skip_settled_polish, as the reduced step does in every
  /// step): one residual evaluation and solve fewer on most sub-steps, the
  /// invariants at round-off either way (docs/accuracy-cost.md).
  bool skip_settled_polish_in_substeps = true;
};

/// The direct solution of Hamilton's law per step (docs/theory.md):
/// Newton on (dq, mu) with the constraints appended by Lagrange multipliers.
class HamiltonScheme final : public EndpointStep {
 public:
  /// `system` must outlive the scheme.
  HamiltonScheme(const System& system, HamiltonOptions options);
  ~HamiltonScheme() override;

  std::string_view name() const override;
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override { return steps_; }
  const EnergyAccount* energy_account() const override { return &account_; }
  Storage storage() const;  ///< the Newton matrix's storage chosen for this system

  /// What initialize() found: the rows left out of the step equations.
  const RedundancyReport& redundancy() const { return redundancy_; }
  /// Size of y = (dq, mu) after dropping redundant rows (after initialize()).
  int unknown_count() const;
  /// Entries of the Newton matrix (JacobianMatrix::stored_entries; after initialize()).
  long newton_matrix_entries() const;
  /// Newton's work since initialize() (timed with options.newton.profile).
  const NewtonProfile& newton_profile() const { return newton_.profile(); }

  /// What advance() changes (endpoint_step.hpp; its `carried` multipliers
  /// are the unilateral rows').
  using Checkpoint = StepCheckpoint;
  void save(Checkpoint& c) const override;
  void restore(const Checkpoint& c) override;
  void set_time(double t) override { state_.t = t; }
  void set_stage(int stage, int stages) override;
  /// Sets the velocities (an impact's jump, contact_scheme.hpp).
  void set_velocity(const Vector& v) { state_.v = v; }
  /// Books J of energy taken out outside the step equations (an impact's
  /// loss, contact_scheme.hpp) as dissipated.
  void add_dissipation(double joules) { account_.dissipated += joules; }

  /// Unilateral rows (System::unilateral_constraints()) in the next steps:
  /// active, the gap held at zero like any row, or inactive (the default),
  /// its multiplier zero. The Newton matrix keeps its pattern either way.
  void set_unilateral_active(int row, bool active);
  bool unilateral_active(int row) const;
  /// The same with the frictional modes (hamilton/coulomb_friction.hpp);
  /// set_unilateral_active(row, a) is Active or Inactive.
  void set_unilateral_mode(int row, UnilateralMode mode);
  UnilateralMode unilateral_mode(int row) const;
  /// Their multipliers lambda of the last step (0 while inactive); the row's
  /// force is -G^T lambda, so a contact that pushes has lambda <= 0.
  const Vector& unilateral_lambda() const { return unilateral_lambda_; }

  /// The step equations from state s1 with step h at unknowns y = (dq, mu):
  /// residual R and, if J is given, the dense Jacobian dR/dy (for tests and
  /// diagnostics; not the hot path).
  void step_equations(const State& s1, double h, const Vector& y, Vector& R, Matrix* J);

 private:
  const System& system_;
  HamiltonOptions options_;
  State state_;
  Vector accel_;           ///< last step's (v2 - v1)/h, for the predictor
  double midpoint_ = 0.0;  ///< s, the last step's midpoint: accel_ and state_.lambda belong to it
  StepMeans before_;       ///< the step before it, for the predictor (step_means.hpp)
  StageCorrections corrections_;  ///< the predictor's errors per sub-step of a composition
  int stage_ = -1;                ///< the next step's sub-step in a composition (-1: none)
  Vector unilateral_lambda_;
  EnergyAccount account_;  ///< work of the non-conservative elements since initialize()
  StepWorkMeter meter_;
  Vector y_;
  std::unique_ptr<class StepAssembler> assembler_;  ///< the step equations (internal)
  std::unique_ptr<JacobianMatrix> J_;
  NewtonSolver newton_{0};
  RedundancyReport redundancy_;
  long steps_ = 0;
};

/// Accelerations and multipliers of the index-1 system
/// [M G^T; G 0] [a; lambda] = [f; -bias] at a consistent state.
void index1_accelerations(const System& system, const State& s, Vector& a, Vector& lambda);

}  // namespace hamilton
