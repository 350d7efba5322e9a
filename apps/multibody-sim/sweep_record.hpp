#pragma once
// The quantities a sweep records per run (SweepQuantity): a joint
// coordinate, a body's position or velocity, or a joint's reaction, sampled
// at the initial state and after every step and reduced to one number (the
// end value, the max, min or max |.|, or the first time it crosses a
// threshold). Joint angles are unwrapped along the run, so an angle passing
// pi ("a flip") keeps growing instead of jumping to -pi.

#include <vector>

#include "hamilton/simulation.hpp"
#include "sweep_spec.hpp"

namespace msim {

class SweepRecorder final : public hamilton::Observer {
 public:
  // Resolves the names in `sim`'s model and samples the initial state; a
  // name that is not there (or a reaction the scheme has no multipliers for)
  // is a ModelError naming the quantity's place in the sweep file.
  SweepRecorder(const hamilton::Simulation& sim, const std::vector<SweepQuantity>& quantities);

  void on_start(const hamilton::System&, const hamilton::State&) override {}
  void on_step(const hamilton::State& s, const hamilton::Sample&,
               const hamilton::MetricsAccumulator& m) override;

  // One value per quantity; NaN where it is undefined (a threshold never crossed).
  std::vector<double> values() const;
  // The run's metrics (nullptr before the first step).
  const hamilton::MetricsAccumulator* metrics() const { return metrics_; }

 private:
  struct Track {
    const SweepQuantity* q;
    int coordinate = 0;   // index among the joint's coordinates
    bool angle = false;   // unwrapped
    double raw = 0.0;     // last sample as read (angles in (-pi, pi])
    double value = 0.0;   // last sample (unwrapped)
    double t = 0.0;       // its time
    double result = 0.0;  // the reduction so far
    bool crossed = false;
  };
  double read(const Track& k) const;
  void sample(Track& k, double t);

  const hamilton::Simulation& sim_;
  std::vector<Track> tracks_;
  const hamilton::MetricsAccumulator* metrics_ = nullptr;
};

}  // namespace msim
