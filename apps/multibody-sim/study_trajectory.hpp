#pragma once
// The trajectory every scheme shares, whatever its own variables: the world
// position of each body's centre of mass, x_b = B_b(c_b) q_b (the body's
// linear point map), sampled at common times t_k = k * sample_dt and at the
// final time. The study measures trajectory errors on it.

#include <vector>

#include "hamilton/simulator.hpp"

namespace msim {

struct SampledTrajectory {
  std::vector<double> times;                // s: 0, sample_dt, 2 sample_dt, ...
  std::vector<hamilton::Vector> positions;  // per time: 3 per body, m
  double final_time = 0.0;
  hamilton::Vector final_positions;  // at the run's last state
};

// Records a SampledTrajectory while the run goes, then forwards every step
// to `next` (may be null).
class TrajectorySampler final : public hamilton::Observer {
 public:
  TrajectorySampler(const hamilton::System& system, double sample_dt,
                    hamilton::Observer* next = nullptr);
  void on_start(const hamilton::System& system, const hamilton::State& s) override;
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator& m) override;
  SampledTrajectory trajectory;

 private:
  hamilton::Vector centres(const hamilton::State& s) const;
  std::vector<hamilton::Matrix> maps_;  // 3 x n_b point map of each centre of mass
  std::vector<int> offsets_;
  double sample_dt_;
  hamilton::Observer* next_;
};

struct TrajectoryError {
  double final = 0.0;  // at the final time
  double max = 0.0;    // over the common sample times and the final time
};

// max_b |x_b - x_b,ref| / length_scale; NaN when the run stopped early.
TrajectoryError trajectory_error(const SampledTrajectory& run, const SampledTrajectory& reference,
                                 double length_scale);

// The size of the motion: the largest distance of any centre of mass from
// its initial position over the samples (1 m if nothing moves).
double motion_length_scale(const SampledTrajectory& trajectory);

// Richardson extrapolation of a method of order p from runs at h and h/2
// (same sample times): fine + (fine - coarse) / (2^p - 1).
SampledTrajectory richardson(const SampledTrajectory& coarse, const SampledTrajectory& fine,
                             int order);

}  // namespace msim
