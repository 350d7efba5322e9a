#include "study_reference.hpp"

#include <cmath>
#include <cstdio>

#include "hamilton/errors.hpp"
#include "progress_bar.hpp"
#include "study_run.hpp"

namespace msim {

Reference endpoint_reference(const hamilton::Model& model, const Overrides& overrides, double h,
                             double sample_dt, int order, bool progress) {
  if (order != 2 && order != 4)
    throw hamilton::ModelError("--reference-order: 2 or 4, got " + std::to_string(order));
  Reference ref;
  ref.dt = h;
  ref.order = order;
  std::vector<SampledTrajectory> runs;
  for (double step : {h, h / 2, h / 4}) {
    Overrides o = overrides;
    o.scheme = "endpoint";
    o.order = order;
    o.adaptive = false;
    o.dt = step;
    hamilton::RunOptions options = run_options(model, o);
    char label[64];
    std::snprintf(label, sizeof label, "reference, endpoint order %d dt %g ", order, step);
    options.progress = progress_bar(progress, label);
    StudyRun run = run_sampled(model, scheme_spec(model, o), options, sample_dt, 1);
    if (!run.summary.completed)
      throw hamilton::ModelError("the reference run (endpoint, dt " + std::to_string(step) +
                                 " s) failed: " + run.summary.failure->reason +
                                 "; choose a smaller --reference-dt");
    ref.seconds += run.median_step_seconds;
    ref.description = run.description;
    runs.push_back(std::move(run.trajectory));
  }
  const SampledTrajectory r1 = richardson(runs[0], runs[1], order);
  ref.trajectory = richardson(runs[1], runs[2], order);
  ref.length_scale = motion_length_scale(ref.trajectory);
  ref.error_estimate = trajectory_error(r1, ref.trajectory, ref.length_scale).max;
  const double d01 = trajectory_error(runs[0], runs[1], 1.0).max;
  const double d12 = trajectory_error(runs[1], runs[2], 1.0).max;
  ref.observed_order = d12 > 0.0 ? std::log2(d01 / d12) : 0.0;
  return ref;
}

}  // namespace msim
