#pragma once
// The index-2 DAE baseline (THEORY.md section 5; the paper's Eqs. 11-16
// with 18), integrated by SUNDIALS IDA (variable-order BDF) with its own
// steps and stopped at each output time (h in advance(h) is the output
// interval). Unknowns Y = (q, v, lambda), residual
//
//   q' - v                              = 0
//   M v' - f(q, v, t) + G(q, t)^T lambda = 0
//   G(q, t) v + g_t(q, t)               = 0   (velocity constraint, Eq. 18)
//
// q and v are differential, lambda algebraic (IDASetId) and, as the paper did
// with DASPK, excluded from the local error test (IDASetSuppressAlg). Only the
// velocity constraint is imposed, so the position constraint g(q) drifts.
// Consistent initial values: q, v from the given (consistent) state, v' = a
// and lambda from the index-1 system [M G^T; G 0] [a; lambda] = [f; -bias].
// Dense direct linear solver, difference-quotient Jacobian; needs
// independent constraint rows. state().lambda is IDA's lambda at the output
// time (interpolated, like q and v).
//
// Defaults are the CVODE baseline's, so that the two compare at equal
// settings: rtol = 1e-8, atol = 1e-10 (on every component), at most 1e5
// internal steps per output interval. Results depend strongly on the
// tolerances (loose ones show the paper's large energy error): always state them.

#include <memory>
#include <string>

#include "hamilton/scheme.hpp"

namespace hamilton {

struct IdaOptions {
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 100000;  // internal steps per output interval
};

class IdaScheme final : public Scheme {
 public:
  // The system must be finalized. Throws ModelError for invalid tolerances.
  IdaScheme(const System& system, IdaOptions options = {});
  ~IdaScheme() override;
  IdaScheme(const IdaScheme&) = delete;
  IdaScheme& operator=(const IdaScheme&) = delete;

  std::string_view name() const override { return "ida"; }
  // E.g. "IDA index-2 DAE (velocity constraint), rtol 1e-8, atol 1e-10".
  std::string description() const override;

  // Throws ModelError when s0 has the wrong size or the constraint rows are
  // dependent at s0.
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override;

 private:
  class Residual;
  class Integrator;
  const System& system_;
  IdaOptions options_;
  std::unique_ptr<Residual> residual_;
  std::unique_ptr<Integrator> integrator_;
  State state_;
};

}  // namespace hamilton
