#pragma once
// Scalar functions of time for applied loads, from a small closed set that a
// model file can state without an expression parser:
//
//   constant  f(t) = value
//   sine      f(t) = offset + amplitude sin(2 pi frequency t + phase),
//             frequency in Hz, phase in rad
//   ramp      f(t) = slope max(0, t - start), stopped at `saturation` when
//             given (|f| <= |saturation|; saturation has the sign of slope)
//   table     piecewise linear through (times[i], values[i]), times strictly
//             increasing; the end values outside [times[0], times[n-1]]
//
// A vector load is three of them, one per world component (TimeFunction3).
// A TimeFunction is a value; evaluating it allocates nothing (the table is
// searched by bisection in its own storage). Bad parameters throw ModelError
// with a message naming the parameter.

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class TimeFunction {
 public:
  struct Constant {
    double value = 0.0;
  };
  struct Sine {
    double amplitude = 0.0;
    double frequency = 0.0;  ///< Hz
    double phase = 0.0;      ///< rad
    double offset = 0.0;
  };
  struct Ramp {
    double slope = 0.0;  ///< per second
    double start = 0.0;  ///< s
    std::optional<double> saturation;
  };
  struct Table {
    std::vector<double> times;  ///< s, strictly increasing
    std::vector<double> values;
  };

  TimeFunction() : f_(Constant{}) {}
  /// Each checks its parameters: finite; frequency >= 0; a saturation that is
  /// non-zero with the sign of a non-zero slope; a table with at least one
  /// point, as many values as times, times strictly increasing.
  TimeFunction(Constant c);
  TimeFunction(Sine s);
  TimeFunction(Ramp r);
  TimeFunction(Table t);

  double operator()(double t) const;
  /// df/dt and d2f/dt2 (prescribed motion needs them for consistent rates and
  /// accelerations). Ramps and tables are piecewise linear: their derivative
  /// is the slope of the piece (right-continuous at a kink), the second
  /// derivative 0.
  double derivative(double t) const;
  double second_derivative(double t) const;

 private:
  std::variant<Constant, Sine, Ramp, Table> f_;
};

/// A vector-valued function of time, one TimeFunction per component.
using TimeFunction3 = std::array<TimeFunction, 3>;

/// (f[0](t), f[1](t), f[2](t)).
Vector3 value_at(const TimeFunction3& f, double t);

}  // namespace hamilton
