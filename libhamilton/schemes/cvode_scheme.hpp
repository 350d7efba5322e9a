#pragma once
// The ODE baseline (docs/theory.md, baselines): the equations of motion integrated
// by SUNDIALS CVODE with its own variable steps and orders, stopped at each
// output time (advance(h) integrates to state().t + h; h is the output
// interval, not a step).
//
// Two ODE forms:
// - Minimal (the paper's Eqs. 4-7): one particle on a graph surface
//   z = f(x, y) with potentials only. The constraint is substituted, so the
//   state is (x, y, u, v) and, with n = grad f and H = hess f,
//     m [(I + n n^T) a + n (u^T H u)] = F_xy + F_z n,
//   F the applied force -dV/dq at q = (x, y, f). The full state is rebuilt as
//   q = (x, y, f), v = (u, v, n.u): both constraints hold to round-off.
// - Index1 (any System): y = (q, v), the accelerations from
//     [M G^T; G 0] [a; lambda] = [f; -bias].
//   Only the second derivative of the constraints is imposed, so g(q) and
//   G v drift with the integration error. Needs independent constraint rows
//   (a nonsingular matrix above).
// Auto picks Minimal where it applies, otherwise Index1.
//
// Adams uses the fixed-point nonlinear solver (as LSODE's nonstiff Adams
// option, the paper's choice); BDF uses Newton. In the index-1 form the
// right-hand side solves the saddle-point system sparsely and BDF's Newton
// matrix is condensed to one sparse matrix of its size, factorized by
// SUNDIALS' KLU (cvode_scheme.cpp, docs/theory.md, baselines): O(n) per
// step on a chain. The minimal form (4 unknowns) keeps the dense direct
// solver with a difference-quotient Jacobian.
//
// Defaults: rtol = 1e-8 and atol = 1e-10 (one absolute tolerance for every
// component, m or m/s), at most 1e5 internal steps per output interval.
// Why: on the bowl (coordinates and rates of order 1) they keep the energy
// error below about 2e-7 relative over 5 s, under the paper's LSODE run, at
// a few hundred internal steps; atol sits 100 times below rtol times that
// scale, so the relative test governs except near zero crossings. Results
// depend strongly on the tolerances: always state them, and sweep them.
//
// state().lambda: Index1, the multipliers of the index-1 system at the output
// time; Minimal, the multiplier of the equivalent Cartesian system,
// M a_cart = f - G^T lambda, from the reduced acceleration at the output time.

#include <memory>
#include <string>

#include "hamilton/scheme.hpp"

namespace hamilton {

struct CvodeOptions {
  enum class Method { Adams, Bdf };
  enum class Form { Auto, Minimal, Index1 };
  Method method = Method::Adams;
  Form form = Form::Auto;
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 100000;  // internal steps per output interval
};

class CvodeScheme final : public Scheme {
 public:
  // The system must be finalized. Throws ModelError for invalid tolerances,
  // or when form is Minimal and the system does not fit it.
  CvodeScheme(const System& system, CvodeOptions options = {});
  ~CvodeScheme() override;
  CvodeScheme(const CvodeScheme&) = delete;
  CvodeScheme& operator=(const CvodeScheme&) = delete;

  // True when the minimal (constraint-eliminated) form applies; else why_not says why.
  static bool minimal_form_applies(const System& system, std::string* why_not);

  std::string_view name() const override { return "cvode"; }
  // E.g. "CVODE Adams, minimal coordinates, rtol 1e-08, atol 1e-10".
  std::string description() const override;
  CvodeOptions::Method method() const { return options_.method; }
  // The form in use: Minimal or Index1, never Auto.
  CvodeOptions::Form form() const { return options_.form; }

  // Throws ModelError when s0 has the wrong size or, in the index-1 form,
  // the constraint rows are dependent at s0.
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override;

 private:
  class Ode;
  class MinimalOde;
  class Index1Ode;
  class Integrator;
  const System& system_;
  CvodeOptions options_;
  std::unique_ptr<Ode> ode_;
  std::unique_ptr<Integrator> integrator_;
  State state_;
};

}  // namespace hamilton
