#include "hamilton/composed_scheme.hpp"

#include <stdexcept>

namespace hamilton {

ComposedScheme::ComposedScheme(std::unique_ptr<EndpointStep> step, const Composition& composition)
    : step_(std::move(step)), composition_(composition) {
  if (!step_) throw std::logic_error("ComposedScheme: no endpoint step to compose");
}

std::string ComposedScheme::description() const {
  return step_->description() + ", order " + std::to_string(composition_.order) + " (" +
         std::string(composition_.name) + " composition, " +
         std::to_string(composition_.gamma.size()) + " sub-steps)";
}

void ComposedScheme::initialize(const State& s0) {
  step_->initialize(s0);
  substep_start_ = s0.q;
  last_substep_ = 0.0;
  steps_ = 0;
}

StepReport ComposedScheme::advance(double h) {
  step_->save(start_);
  StepReport total;
  const int stages = static_cast<int>(composition_.gamma.size());
  for (int k = 0; k < stages; ++k) {
    substep_start_ = step_->state().q;  // same size every time: no allocation
    const double t_end_of_last = step_->state().t;
    step_->set_stage(k, stages);
    StepReport r = step_->advance(composition_.gamma[static_cast<std::size_t>(k)] * h);
    total.newton_iterations += r.newton_iterations;
    if (!r.ok()) {
      step_->set_stage(-1, stages);
      step_->restore(start_);  // the whole composed step failed: back to its start
      r.newton_iterations = total.newton_iterations;
      return r;
    }
    last_substep_ = step_->state().t - t_end_of_last;
  }
  step_->set_stage(-1, stages);
  // The sub-steps' times sum to h only to round-off: the step ends at t + h.
  step_->set_time(start_.state.t + h);
  ++steps_;
  return total;
}

void ComposedScheme::save(StepCheckpoint& c) const { step_->save(c); }

void ComposedScheme::restore(const StepCheckpoint& c) { step_->restore(c); }

}  // namespace hamilton
