#pragma once
// The endpoint step of higher order: a symmetric composition (composition.hpp)
// of endpoint steps, augmented or reduced (endpoint_step.hpp). One advance(h)
// takes the sub-steps gamma_i h in turn, some of them backward; every
// sub-step conserves the discrete energy and ends on the constraints, so the
// composed step does too. A sub-step that fails returns the scheme to the
// start of the composed step.

#include <memory>

#include "hamilton/composition.hpp"
#include "hamilton/endpoint_step.hpp"

namespace hamilton {

/// A composition of endpoint steps (docs/theory.md, "Higher order by composition").
class ComposedScheme final : public EndpointStep {
 public:
  /// `step` is the endpoint step each sub-step takes; `composition` is copied.
  ComposedScheme(std::unique_ptr<EndpointStep> step, const Composition& composition);

  std::string_view name() const override { return step_->name(); }
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return step_->state(); }
  long internal_steps() const override { return steps_; }
  const EnergyAccount* energy_account() const override { return step_->energy_account(); }
  const Vector* last_substep_start() const override { return &substep_start_; }
  double last_substep() const override { return last_substep_; }
  /// The stepping state, for undoing a whole composed step (adaptive steps).
  void save(StepCheckpoint& c) const override;
  void restore(const StepCheckpoint& c) override;
  void set_time(double t) override { step_->set_time(t); }

  const Composition& composition() const { return composition_; }
  int order() const { return composition_.order; }
  /// The endpoint step each sub-step is.
  const EndpointStep& step() const { return *step_; }

 private:
  std::unique_ptr<EndpointStep> step_;
  Composition composition_;
  StepCheckpoint start_;  // the composed step's start, to undo a failure
  Vector substep_start_;
  double last_substep_ = 0.0;
  long steps_ = 0;
};

}  // namespace hamilton
