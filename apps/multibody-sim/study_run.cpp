#include "study_run.hpp"

#include <algorithm>

namespace msim {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

StudyRun run_sampled(const hamilton::Model& model, const hamilton::SchemeSpec& spec,
                     const hamilton::RunOptions& options, double sample_dt, int repeat,
                     hamilton::Observer* observer, double repeat_limit_seconds) {
  StudyRun out;
  std::vector<double> times;
  for (int rep = 0; rep < std::max(1, repeat); ++rep) {
    auto scheme = hamilton::make_scheme(model.system, spec);
    TrajectorySampler sampler(model.system, sample_dt, rep == 0 ? observer : nullptr);
    hamilton::RunOptions o = options;
    if (rep > 0) o.progress = {};
    auto s = hamilton::simulate(model.system, *scheme, model.initial.state, o, &sampler);
    times.push_back(s.step_seconds);
    if (rep == 0) {
      out.summary = std::move(s);
      out.trajectory = std::move(sampler.trajectory);
      out.description = scheme->description();
      if (!out.summary.completed) break;  // a failure is not worth timing again
    }
    if (times.front() > repeat_limit_seconds) break;
  }
  out.median_step_seconds = median(times);
  out.repetitions = int(times.size());
  return out;
}

}  // namespace msim
