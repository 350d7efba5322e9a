#include "study_trajectory.hpp"

#include <cmath>
#include <limits>

#include "hamilton/errors.hpp"

namespace msim {

using hamilton::Vector;

TrajectorySampler::TrajectorySampler(const hamilton::System& system, double sample_dt,
                                     hamilton::Observer* next)
    : sample_dt_(sample_dt), next_(next) {
  for (const auto& body : system.bodies()) {
    maps_.push_back(body->point_map(body->centre_of_mass()));
    offsets_.push_back(body->offset());
  }
}

Vector TrajectorySampler::centres(const hamilton::State& s) const {
  Vector x(3 * long(maps_.size()));
  for (std::size_t b = 0; b < maps_.size(); ++b)
    x.segment<3>(3 * long(b)) = maps_[b] * s.q.segment(offsets_[b], maps_[b].cols());
  return x;
}

void TrajectorySampler::on_start(const hamilton::System& system, const hamilton::State& s) {
  trajectory.times.assign(1, s.t);
  trajectory.positions.assign(1, centres(s));
  trajectory.final_time = s.t;
  trajectory.final_positions = trajectory.positions.front();
  if (next_) next_->on_start(system, s);
}

void TrajectorySampler::on_step(const hamilton::State& s, const hamilton::Sample& sample,
                                const hamilton::MetricsAccumulator& m) {
  trajectory.final_time = s.t;
  trajectory.final_positions = centres(s);
  // Step ends are sums of steps: allow their round-off when matching the grid.
  const double next_sample = double(trajectory.times.size()) * sample_dt_;
  if (std::abs(s.t - next_sample) <= 1e-6 * sample_dt_) {
    trajectory.times.push_back(next_sample);
    trajectory.positions.push_back(trajectory.final_positions);
  }
  if (next_) next_->on_step(s, sample, m);
}

namespace {
double max_point_distance(const Vector& a, const Vector& b) {
  double d = 0.0;
  for (long i = 0; i + 2 < a.size(); i += 3)
    d = std::max(d, (a.segment<3>(i) - b.segment<3>(i)).norm());
  return d;
}
}  // namespace

TrajectoryError trajectory_error(const SampledTrajectory& run, const SampledTrajectory& reference,
                                 double length_scale) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (run.times.size() != reference.times.size() ||
      std::abs(run.final_time - reference.final_time) > 1e-9 * (1.0 + reference.final_time))
    return {nan, nan};
  TrajectoryError e;
  e.final = max_point_distance(run.final_positions, reference.final_positions) / length_scale;
  e.max = e.final;
  for (std::size_t k = 0; k < run.times.size(); ++k)
    e.max = std::max(e.max,
                     max_point_distance(run.positions[k], reference.positions[k]) / length_scale);
  return e;
}

double motion_length_scale(const SampledTrajectory& trajectory) {
  double L = 0.0;
  for (const auto& x : trajectory.positions)
    L = std::max(L, max_point_distance(x, trajectory.positions.front()));
  return L > 1e-12 ? L : 1.0;
}

SampledTrajectory richardson(const SampledTrajectory& coarse, const SampledTrajectory& fine,
                             int order) {
  if (coarse.times.size() != fine.times.size())
    throw std::logic_error("richardson: the two runs have different sample times");
  const double f = 1.0 / (std::pow(2.0, order) - 1.0);
  SampledTrajectory r = fine;
  for (std::size_t k = 0; k < r.positions.size(); ++k)
    r.positions[k] += f * (fine.positions[k] - coarse.positions[k]);
  r.final_positions += f * (fine.final_positions - coarse.final_positions);
  return r;
}

}  // namespace msim
