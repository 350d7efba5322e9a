#pragma once
// A predictor from past steps: the increments of the last few steps (the
// reduced step's tree increments) and their sizes, extrapolated by the
// polynomial through the step ends, for a step of any size and sign (a
// composed step's sub-steps are unequal and some negative). At the step
// sizes the studies run, the cubic through the last four step ends starts
// Newton as close as a Taylor step from v1 and the last acceleration does,
// without mapping that step onto the tree's increments (a least squares on
// the tangent). Higher degrees start it worse there: they extrapolate farther
// past the sub-steps' spread (docs/accuracy-cost.md).

#include <array>

#include "hamilton/types.hpp"

namespace hamilton {

class IncrementHistory {
 public:
  /// Step ends the polynomial passes through besides the last one: cubic.
  static constexpr int depth = 3;

  /// Forgets the steps (a new start) and sizes the buffers for increments
  /// of `size` (allocated here, not per step).
  void reset(Index size);
  /// Books an accepted step of h with this increment (same size every time
  /// after the first: no allocation).
  void push(double h, const Vector& increment);
  /// The increment of a step of h from the last step end, extrapolated;
  /// false (out untouched) until `depth` steps are booked, or when two of
  /// the step ends (nearly) coincide, as a step and its reverse leave.
  bool predict(double h, Vector& out) const;

 private:
  std::array<Vector, depth> increments_;  // ring, newest at head_
  std::array<double, depth> sizes_{};
  int head_ = 0;
  int count_ = 0;
};

}  // namespace hamilton
