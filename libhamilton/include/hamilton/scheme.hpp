#pragma once
// A time-stepping scheme advances a System's state. The Hamilton's-law
// schemes take fixed steps h; the SUNDIALS baselines integrate with their
// own internal steps and stop at each output time.

#include <cmath>
#include <memory>
#include <string>
#include <string_view>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

struct ContactTally;
struct EnergyAccount;

/// The same step size to round-off: a step that ends on a grid time is
/// t_k - t, which differs from dt in its last bits; a matrix or a predictor
/// kept for one step size serves such a step too, and a step this close to
/// the interval's end lands on it.
inline bool same_step_size(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }

/// How a step ended: Ok, or the kind of failure.
/// Interrupted: the run was asked to stop (RunOptions::cancel), not a numerical failure.
/// ContactReached: a contact or joint limit the scheme cannot hold was
/// reached (unilateral_guard.hpp).
enum class StepStatus {
  Ok,
  NotConverged,
  Diverged,
  Singular,
  NonFinite,
  SolverError,
  Interrupted,
  ContactReached
};
/// "ok", "not converged", ... as printed in reasons and summaries.
const char* to_string(StepStatus s);

/// What one advance() did.
struct StepReport {
  StepStatus status = StepStatus::Ok;
  int newton_iterations = 0;    ///< linear solves of the step (0 for SUNDIALS)
  std::string reason;           ///< empty when Ok; one line otherwise
  EquationOrigin worst;         ///< equation with the largest residual, on failure
  double worst_residual = 0.0;  ///< its normalised residual
  bool ok() const { return status == StepStatus::Ok; }
};

/// A time-stepping scheme over one System (endpoint, midpoint, implicit, cvode, ida).
class Scheme {
 public:
  virtual ~Scheme() = default;
  /// The scheme's name as the model and the CLI spell it ("endpoint").
  virtual std::string_view name() const = 0;
  /// One line: what the scheme is and its settings (tolerances, method).
  virtual std::string description() const = 0;
  /// s0 must satisfy the position and velocity constraints (see initial_conditions.hpp).
  virtual void initialize(const State& s0) = 0;
  /// Advances from state().t to state().t + h.
  virtual StepReport advance(double h) = 0;
  /// The current state (t in s; q, v, lambda in the system's coordinates).
  virtual const State& state() const = 0;
  /// Steps taken by the integrator itself (SUNDIALS); equals advance() calls otherwise.
  virtual long internal_steps() const = 0;
  /// When advance() takes several steps (composed and adaptive endpoint
  /// steps), state().lambda holds the multipliers of the last of them: its
  /// start coordinates and length (s, negative for a backward sub-step).
  /// nullptr when the multipliers belong to the whole advance() or to the state.
  virtual const Vector* last_substep_start() const { return nullptr; }
  virtual double last_substep() const { return 0.0; }
  /// What the contacts and joint limits did (impacts, releases, the
  /// energy impacts took); nullptr for a scheme without unilateral rows.
  virtual const ContactTally* contacts() const { return nullptr; }
  /// The work of the non-conservative elements since initialize(), as the
  /// step equations apply it (energy_account.hpp); nullptr for a scheme
  /// that keeps none (the baselines: the metrics then estimate it).
  virtual const EnergyAccount* energy_account() const { return nullptr; }
};

}  // namespace hamilton
