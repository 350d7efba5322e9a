#pragma once
// The index-2 DAE baseline (docs/theory.md, baselines; the paper's Eqs. 11-16
// with 18), integrated by SUNDIALS IDA (variable-order BDF) with its own
// steps and stopped at each output time (h in advance(h) is the output
// interval). Two forms:
//
// - Index2 (default, the paper's): unknowns Y = (q, v, Lambda), residual
//     q' - v                                = 0
//     M v' - f(q, v, t) + G(q, t)^T Lambda' = 0
//     G(q, t) v + g_t(q, t)                 = 0   (velocity constraint, Eq. 18)
//   Only the velocity constraint is imposed, so g(q) drifts.
// - Ggl (Gear-Gupta-Leimkuhler stabilised index 2): Y = (q, v, Lambda, Mu),
//     q' - v + G^T Mu' = 0,  the momentum row as above,  g(q, t) = 0,  G v + g_t = 0;
//   Mu' = 0 on the exact solution: both constraints hold to the Newton tolerance.
//
// The multipliers are integrated, lambda = Lambda' (and mu = Mu'): the same
// DAE, but IDA's Newton iteration then solves for Lambda = h lambda-sized
// increments. With lambda itself as the unknown, round-off of order
// eps |v| / h in the index-2 rows makes lambda's Newton correction grow as
// 1/h, so at the tight tolerances (rtol <= 1e-8) the corrector never passed
// its convergence test and each failure shrank h further (S4: IDA_CONV_FAIL at
// t = 0, h = 4e-15). q and v are differential; Lambda and Mu, as the paper
// did with lambda under DASPK, are excluded from the local error test
// (IDASetId, IDASetSuppressAlg).
//
// Consistent initial values: q, v from the given (consistent) state,
// Lambda = Mu = 0, v' = a and Lambda' = lambda from the index-1 system
// [M G^T; G 0] [a; lambda] = [f; -bias]. Dependent constraint rows (closed
// loops of spatial joints) are found at the initial state and left out as
// the endpoint scheme and CVODE do: each becomes Lambda_r = 0 (and Mu_r = 0),
// its condition implied by the rows kept; they are logged and counted in
// description(). A matrix [M G^T; G 0] still singular without them is
// refused. Newton matrix dF/dY + c_j dF/dY' assembled sparse, component by
// component (sparse_derivatives.hpp), and factorized by SUNDIALS' KLU.
// state().lambda is IDA's Lambda' at the output time (interpolated, like q and v).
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
  enum class Form { Index2, Ggl };
  Form form = Form::Index2;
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
  // E.g. "IDA index-2 DAE (velocity constraint, ...), rtol 1e-8, atol 1e-10".
  std::string description() const override;

  // Throws ModelError when s0 has the wrong size or [M G^T; G 0] is singular
  // at s0 with the dependent rows left out.
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override;
  // Dependent constraint rows left out at initialize().
  std::size_t dropped_rows() const;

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
