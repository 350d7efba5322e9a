#pragma once
// A predictor's correction learnt from the same sub-step of the last
// composed steps. Sub-step k of a composition has the same size in every
// composed step, and the step's own predictor (step_means.hpp,
// increment_history.hpp) misses sub-step k's solution by an error that
// depends on the sub-step's size and place in the pattern and varies
// smoothly from one composed step to the next (O(h^2) times the motion's
// derivatives there). Adding the last composed steps' errors at sub-step k,
// extrapolated linearly in time, leaves their change (measured: Newton's
// first residual 1.6-14x smaller per sub-step on the bowl, the four-bar and
// the UR5, docs/accuracy-cost.md). Only a predictor: Newton converges to the
// same solution.

#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class StageCorrections {
 public:
  /// Forgets every correction and sizes the buffers for `stages` sub-steps
  /// of `size` unknowns (allocated here, not per step).
  void reset(int stages, Index size);
  /// Stages booked for (0: none; corrections are then never applied).
  int stages() const { return int(stages_.size()); }
  /// Sub-step `stage` of size h starts at t from the guess y: keeps the
  /// guess (its error is booked by accept()) and adds the correction
  /// extrapolated from the last composed steps' same sub-step, where they
  /// had the same size and lie within reach. stage < 0 or >= stages():
  /// nothing (a step outside a composition).
  void correct(int stage, double t, double h, Vector& y);
  /// The sub-step correct() last prepared converged to `solution`: books
  /// its predictor's error (same size every time: no allocation).
  void accept(const Vector& solution);

 private:
  struct Stage {
    Vector error[2];  // newest first
    double time[2] = {0.0, 0.0};
    double h = 0.0;
    int count = 0;  // errors held, at size h
  };
  std::vector<Stage> stages_;
  Vector guess_;  // the last prepared sub-step's uncorrected guess
  int pending_ = -1;
  double pending_t_ = 0.0, pending_h_ = 0.0;
};

}  // namespace hamilton
