#pragma once
// A time-stepping scheme advances a System's state. The Hamilton's-law
// schemes take fixed steps h; the SUNDIALS baselines integrate with their
// own internal steps and stop at each output time.

#include <memory>
#include <string>
#include <string_view>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

enum class StepStatus { Ok, NotConverged, Diverged, Singular, NonFinite, SolverError };
const char* to_string(StepStatus s);

struct StepReport {
  StepStatus status = StepStatus::Ok;
  int newton_iterations = 0;
  std::string reason;    // empty when Ok; one line otherwise
  EquationOrigin worst;  // equation with the largest residual, on failure
  double worst_residual = 0.0;
  bool ok() const { return status == StepStatus::Ok; }
};

class Scheme {
 public:
  virtual ~Scheme() = default;
  virtual std::string_view name() const = 0;
  // One line: what the scheme is and its settings (tolerances, method).
  virtual std::string description() const = 0;
  // s0 must satisfy the position and velocity constraints (see initial_conditions.hpp).
  virtual void initialize(const State& s0) = 0;
  // Advances from state().t to state().t + h.
  virtual StepReport advance(double h) = 0;
  virtual const State& state() const = 0;
  // Steps taken by the integrator itself (SUNDIALS); equals advance() calls otherwise.
  virtual long internal_steps() const = 0;
};

}  // namespace hamilton
