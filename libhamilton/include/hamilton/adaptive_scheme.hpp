#pragma once
// Adaptive step size for the endpoint scheme, at any order: each step is
// taken whole and as two halves, their difference estimates the halves'
// local error in the positions (step doubling, err = |q_h/2,h/2 - q_h| /
// (2^p - 1)), the
// halves' result is kept when the error is within tolerance, and a PI
// controller chooses the next size. Rejected steps and Newton failures
// retry smaller. Every accepted step is endpoint steps, so the discrete
// energy and the constraints stay exact whatever the sizes. advance(H)
// lands on t + H exactly (the output times), like the SUNDIALS schemes.

#include "hamilton/composed_scheme.hpp"

namespace hamilton {

/// Tolerances and limits of the adaptive endpoint scheme.
struct AdaptiveOptions {
  double rtol = 1e-8;       ///< relative tolerance of the local error per step
  double atol = 1e-10;      ///< absolute tolerance (m, m/s, or 1 for directors)
  double min_step = 1e-12;  ///< s; a step that must go below this fails the run
  double initial_step = 0;  ///< s; 0: the first advance()'s length
};

/// The endpoint scheme (any order, any endpoint step) with step-doubling error control.
class AdaptiveScheme final : public Scheme {
 public:
  /// `step` is the endpoint step (augmented or reduced) the composition takes.
  AdaptiveScheme(std::unique_ptr<EndpointStep> step, const Composition& composition,
                 const AdaptiveOptions& adaptive);

  std::string_view name() const override { return inner_.name(); }
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return inner_.state(); }
  long internal_steps() const override { return accepted_; }
  const EnergyAccount* energy_account() const override { return inner_.energy_account(); }
  const Vector* last_substep_start() const override { return inner_.last_substep_start(); }
  double last_substep() const override { return inner_.last_substep(); }

  long rejected_steps() const { return rejected_; }   ///< error above tolerance
  long newton_failures() const { return failures_; }  ///< retried smaller
  double smallest_step() const { return smallest_; }  ///< s, accepted
  double largest_step() const { return largest_; }    ///< s, accepted
  const ComposedScheme& composed() const { return inner_; }

 private:
  // Weighted RMS of the estimated local error (<= 1: accept).
  double error_norm(const State& halves) const;
  ComposedScheme inner_;
  AdaptiveOptions options_;
  StepCheckpoint start_;
  Vector q_whole_;  // the whole step's positions
  double h_ = 0.0;  // next step size (magnitude)
  double previous_error_ = 1.0;
  bool previous_rejected_ = false;
  long accepted_ = 0, rejected_ = 0, failures_ = 0;
  double smallest_ = 0.0, largest_ = 0.0;
};

}  // namespace hamilton
