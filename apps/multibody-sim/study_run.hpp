#pragma once
// One run of the study: a scheme at one step size (or tolerance), repeated
// for timing, with the shared trajectory sampled on the way.

#include <string>

#include "model/model.hpp"
#include "schemes/scheme_factory.hpp"
#include "study_trajectory.hpp"

namespace msim {

struct StudyRun {
  hamilton::RunSummary summary;  // of the first repetition
  SampledTrajectory trajectory;  // of the first repetition
  std::string description;       // the scheme's own, with its tolerances
  // Median over the repetitions of the time inside the scheme's steps
  // (process-internal steady clock; diagnostics and sampling excluded).
  double median_step_seconds = 0.0;
  int repetitions = 0;  // runs timed
};

// Throws ModelError when the scheme refuses the model (e.g. dependent
// constraint rows); a numerical failure is reported in summary instead.
// `observer` sees the first repetition only. A run whose first repetition
// stepped longer than `repeat_limit_seconds` is not repeated: its time is
// far above the timer's noise, and repeating it would cost minutes.
StudyRun run_sampled(const hamilton::Model& model, const hamilton::SchemeSpec& spec,
                     const hamilton::RunOptions& options, double sample_dt, int repeat,
                     hamilton::Observer* observer = nullptr, double repeat_limit_seconds = 1e300);

double median(std::vector<double> v);

}  // namespace msim
