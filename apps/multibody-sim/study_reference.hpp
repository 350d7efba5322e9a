#pragma once
// The study's reference solution: Richardson extrapolation of the endpoint
// scheme (of order 2 or 4, and it runs on every model, including those the
// SUNDIALS baselines refuse). Runs at h, h/2 and h/4 give two
// extrapolations, R1 from (h, h/2) and R2 from (h/2, h/4); R2 is the
// reference, and max_t |R2 - R1| / L, an estimate of R1's error and thus an
// upper bound for R2's, is its stated error. The observed order
// log2(|y_h - y_h/2| / |y_h/2 - y_h/4|) checks that the extrapolation's
// premise (error ~ h^2) holds.

#include "model/model.hpp"
#include "run_setup.hpp"
#include "study_trajectory.hpp"

namespace msim {

struct Reference {
  SampledTrajectory trajectory;  // R2
  double dt = 0.0;               // h
  double length_scale = 1.0;     // L, m: motion_length_scale of R2
  double error_estimate = 0.0;   // max_t |R2 - R1| / L
  double observed_order = 0.0;
  int order = 2;         // of the endpoint runs, and of the extrapolation
  double seconds = 0.0;  // stepping time of the three runs
  std::string description;
};

// Throws ModelError when the endpoint scheme fails on the model (no
// reference, no study).
// `order`: of the endpoint runs (2, 4, 6 or 8).
Reference endpoint_reference(const hamilton::Model& model, const Overrides& overrides, double h,
                             double sample_dt, int order, bool progress);

}  // namespace msim
