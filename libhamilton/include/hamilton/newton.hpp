#pragma once
// Newton's method for the per-step algebraic equations.
//
// Simplified Newton: one factorization serves the iterations (chord steps,
// each a residual evaluation and a solve) while each shrinks the residual by
// `reuse_rate`; the Jacobian is refreshed where one does not.
// Convergence is judged per row, relative to the size of the terms that make
// up the row before they cancel (the problem supplies them), and on the
// increment. Once converged, one more "polish" step with the same
// factorization takes the residual to round-off: a residual of systematic
// sign left at a loose tolerance would accumulate in the energy
// (docs/theory.md, why energy is exact). An iterate whose every row is at
// round-off ends the solve with its own step as the polish (not the first
// iterate on a factorization carried from an earlier solve: that step's
// contraction is not the matrix's rate).
// With `linear_rate`, a solve whose steps on fresh Jacobians keep shrinking
// the residual by less than that factor stops early (NewtonStatus::Linear):
// the matrix, not the iterate, limits the rate, so refreshing it cannot help
// and the caller may change it (the reduced step's exact Jacobian).

#include <string>

#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

/// How a Newton solve ended.
enum class NewtonStatus { Converged, NotConverged, Diverged, Singular, NonFinite, Linear };
/// "converged", "not converged", ...
const char* to_string(NewtonStatus s);

/// Newton's settings (the model's `simulation: newton:` block).
struct NewtonOptions {
  int max_iterations = 25;            ///< linear solves before NotConverged
  double residual_tolerance = 1e-10;  ///< on |R_i| / (term size of row i)
  double increment_tolerance = 1e-9;  ///< on |dy_i| / (|y_i| + increment floor)
  bool polish = true;                 ///< one extra step after convergence
  /// No polish where the converged step, shrinking the residual by the
  /// ratio the step before it did, leaves it at one eps (the polish would
  /// move y by round-off): one residual evaluation and solve fewer. The
  /// first step on a carried factorization does not measure that ratio.
  bool skip_settled_polish = false;
  /// Once converged, chord steps (in place of the single polish) until the
  /// residual the last one leaves, predicted by its contraction, is at most
  /// `floor_fraction` eps of the rows' term sizes, or a step no longer
  /// shrinks it (its round-off floor). Where a step contracts the residual
  /// slowly (a Jacobian without some of its terms), the single polish from
  /// 64 eps leaves it at several eps: a residual whose work, through rows
  /// whose term sizes far exceed their round-off (a long chain's reduced
  /// rows), shows in the energy (docs/accuracy-cost.md).
  bool polish_to_floor = false;
  double floor_fraction = 1.0;
  double divergence_factor = 1e8;  ///< residual growth over the best seen
  /// Keep the last solve's factorization for the next solve too (within a
  /// solve it is always kept while iterations shrink the residual by at
  /// least `reuse_rate`; refactorized at the current iterate when not). The
  /// convergence test is unchanged, so the residual still reaches tolerance.
  bool reuse_jacobian = false;
  double reuse_rate = 0.1;  ///< required residual reduction per chord step
  /// The same for a factorization carried from an earlier solve, until its
  /// first refresh (<= 0: reuse_rate).
  double carried_rate = 0.0;
  /// The linear solver of the Newton matrix (jacobian_matrix.hpp); Auto
  /// chooses by size.
  LinearSolver linear_solver = LinearSolver::Auto;
  /// Stop as NewtonStatus::Linear once kLinearSteps steps in a row, each on
  /// a freshly computed Jacobian, shrink the residual by less than this
  /// (an iterate at round-off excepted); <= 0: never. A Jacobian that leaves
  /// out a term converges only linearly, at a rate no refresh improves.
  double linear_rate = 0.0;
  /// Time assembly, factorization and solves (NewtonProfile); off: counts only.
  bool profile = false;
};

/// Work done by a NewtonSolver since it was made (or reset): counts always,
/// seconds only with NewtonOptions::profile.
struct NewtonProfile {
  long residual_evaluations = 0;       ///< residual only
  long jacobian_evaluations = 0;       ///< residual and Jacobian (assembly)
  long factorizations = 0;             ///< numeric factorizations
  long solves = 0;                     ///< triangular solves
  double assembly_seconds = 0.0;       ///< evaluations with the Jacobian, zeroing included
  double factorization_seconds = 0.0;  ///< s; with the solve that follows it (one sweep)
  double solve_seconds = 0.0;          ///< s; solves with a kept factorization
};

/// What one Newton solve did.
struct NewtonResult {
  NewtonStatus status = NewtonStatus::Converged;  ///< how it ended
  int iterations = 0;                             ///< linear solves
  int jacobian_evaluations = 0;                   ///< 0: a carried factorization served
  /// The normalised residual of the last iterate measured: the converged
  /// step's start, or with polish_to_floor the polish's last (a chord step
  /// taken from it is not measured).
  double residual = 0.0;
  int worst_row = -1;  ///< row with the largest normalised residual
};

/// The equations R(y) = 0 a NewtonSolver solves (a scheme's step).
class NewtonProblem {
 public:
  virtual ~NewtonProblem() = default;
  /// R: residual at y; S: magnitude of the terms of each row (|R_i| <= S_i);
  /// with J, also the Jacobian dR/dy into J->values().
  virtual void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) = 0;
  /// Absolute size below which an increment component counts as zero.
  virtual void increment_floor(const Vector& y, Vector& floor) = 0;
};

/// Newton's method with row-scaled residual and increment tests and a polish step.
class NewtonSolver {
 public:
  /// Steps on fresh Jacobians, each slower than NewtonOptions::linear_rate,
  /// that end a solve as NewtonStatus::Linear: one or two such steps occur
  /// far from the solution with an exact Jacobian too.
  static constexpr int kLinearSteps = 3;
  /// NewtonOptions::polish_to_floor: a chord step that does not shrink the
  /// residual below this fraction of the last one's is at its round-off floor.
  static constexpr double kFloorShrink = 0.5;
  /// For problems of `size` unknowns (buffers allocated here, not per solve).
  explicit NewtonSolver(int size);
  /// Solves R(y) = 0 from the guess y (overwritten), assembling into J.
  NewtonResult solve(NewtonProblem& problem, JacobianMatrix& J, Vector& y,
                     const NewtonOptions& options);

  /// Normalised residual max_i |R_i| / S_i with floors relative to max S.
  static double normalised_residual(const Vector& R, const Vector& S, int* worst_row);

  /// The work done since construction or reset_profile().
  const NewtonProfile& profile() const { return profile_; }
  /// Zeroes profile().
  void reset_profile() { profile_ = {}; }

 private:
  void evaluate(NewtonProblem& problem, JacobianMatrix* J, const Vector& y, bool timed);
  // A fresh matrix's factorization and solve in one (timed as factorization).
  FactorStatus factorize_and_solve(JacobianMatrix& J, bool timed);
  void linear_solve(JacobianMatrix& J, bool timed);
  Vector R_, S_, dy_, floor_;
  NewtonProfile profile_;
};

}  // namespace hamilton
