// The predictor's extrapolation from past steps (increment_history.hpp):
// exact for cubic motion whatever the steps' sizes and signs (a composed
// step's pattern), O(h^4) on smooth motion, and silent where it cannot help.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hamilton/increment_history.hpp"

using hamilton::IncrementHistory;
using hamilton::Vector;

namespace {

// A cubic motion in two coordinates, and a smooth one (not a polynomial).
Vector cubic(double t) {
  Vector q(2);
  q << 1.0 - 2.0 * t + 0.5 * t * t + 3.0 * t * t * t, -0.25 * t * t * t + t;
  return q;
}
Vector smooth(double t) {
  Vector q(2);
  q << std::sin(3.0 * t), std::cos(2.0 * t);
  return q;
}

// Books the steps `sizes` from t0 along `motion`; returns the last end's time.
template <class Motion>
double book(IncrementHistory& history, Motion motion, double t0, const std::vector<double>& sizes) {
  double t = t0;
  for (const double h : sizes) {
    history.push(h, motion(t + h) - motion(t));
    t += h;
  }
  return t;
}

}  // namespace

TEST(IncrementHistory, ExactForCubicMotionAcrossUnequalAndNegativeSteps) {
  // The order-4 triple jump's sub-steps at h = 0.1: 0.135, -0.170, 0.135.
  const double g = 1.0 / (2.0 - std::cbrt(2.0));
  const std::vector<double> sizes{0.1 * g, 0.1 * (1.0 - 2.0 * g), 0.1 * g};
  IncrementHistory history;
  history.reset(2);
  const double t = book(history, cubic, 0.3, sizes);
  Vector d(2);
  for (const double h : {0.1 * g, -0.07, 0.2}) {
    ASSERT_TRUE(history.predict(h, d));
    const Vector exact = cubic(t + h) - cubic(t);
    EXPECT_LT((d - exact).cwiseAbs().maxCoeff(), 1e-14) << "h = " << h;
  }
}

TEST(IncrementHistory, FourthOrderOnSmoothMotion) {
  // Halving the steps divides the extrapolation error by about 2^4 = 16
  // (cubic interpolation: error h^4 q''''/24 times the node polynomial).
  double previous = 0.0;
  for (const double h : {0.04, 0.02, 0.01}) {
    IncrementHistory history;
    history.reset(2);
    const double t = book(history, smooth, 0.5 - 3.0 * h, {h, h, h});  // ends at 0.5
    Vector d(2);
    ASSERT_TRUE(history.predict(h, d));
    const double error = (d - (smooth(t + h) - smooth(t))).cwiseAbs().maxCoeff();
    if (previous > 0.0) {
      EXPECT_NEAR(std::log2(previous / error), 4.0, 0.15) << "h = " << h;
    }
    previous = error;
  }
}

TEST(IncrementHistory, NoPredictionUntilEnoughStepsOrFromCoincidingEnds) {
  IncrementHistory history;
  history.reset(2);
  Vector d = Vector::Constant(2, 7.0);
  book(history, cubic, 0.0, {0.01, 0.01});
  EXPECT_FALSE(history.predict(0.01, d));  // two steps: not enough
  // A step and its reverse end where they started: the nodes coincide.
  book(history, cubic, 0.02, {-0.01});
  EXPECT_FALSE(history.predict(0.01, d));
  EXPECT_EQ(d[0], 7.0);  // untouched
  // The last three steps 0.01, -0.01, 0.01 and then -0.01, 0.01, 0.01
  // revisit an end; three forward steps do not.
  book(history, cubic, 0.01, {0.01});
  EXPECT_FALSE(history.predict(0.01, d));
  book(history, cubic, 0.02, {0.01});
  EXPECT_FALSE(history.predict(0.01, d));
  const double t = book(history, cubic, 0.03, {0.01});
  ASSERT_TRUE(history.predict(0.01, d));
  EXPECT_LT((d - (cubic(t + 0.01) - cubic(t))).cwiseAbs().maxCoeff(), 1e-15);
}
