#include "time_function.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::ostringstream s;
    s << what << " must be finite";
    throw ModelError(s.str());
  }
}

}  // namespace

TimeFunction::TimeFunction(Constant c) : f_(c) { require_finite(c.value, "value"); }

TimeFunction::TimeFunction(Sine s) : f_(s) {
  require_finite(s.amplitude, "amplitude");
  require_finite(s.frequency, "frequency");
  require_finite(s.phase, "phase");
  require_finite(s.offset, "offset");
  if (s.frequency < 0.0) throw ModelError("frequency must be >= 0 (Hz)");
}

TimeFunction::TimeFunction(Ramp r) : f_(r) {
  require_finite(r.slope, "slope");
  require_finite(r.start, "start");
  if (r.saturation) {
    require_finite(*r.saturation, "saturation");
    if (*r.saturation == 0.0 || r.slope == 0.0 || (*r.saturation > 0.0) != (r.slope > 0.0))
      throw ModelError("saturation must be non-zero and have the sign of a non-zero slope");
  }
}

TimeFunction::TimeFunction(Table t) : f_(Constant{}) {
  if (t.times.empty()) throw ModelError("a table needs at least one point");
  if (t.times.size() != t.values.size()) {
    std::ostringstream s;
    s << "a table needs as many values as times (" << t.times.size() << " times, "
      << t.values.size() << " values)";
    throw ModelError(s.str());
  }
  for (std::size_t i = 0; i < t.times.size(); ++i) {
    require_finite(t.times[i], "times");
    require_finite(t.values[i], "values");
    if (i > 0 && !(t.times[i] > t.times[i - 1])) {
      std::ostringstream s;
      s << "times must be strictly increasing: times[" << i << "] = " << t.times[i]
        << " follows times[" << i - 1 << "] = " << t.times[i - 1];
      throw ModelError(s.str());
    }
  }
  f_ = std::move(t);
}

double TimeFunction::operator()(double t) const {
  struct Evaluate {
    double t;
    double operator()(const Constant& c) const { return c.value; }
    double operator()(const Sine& s) const {
      return s.offset + s.amplitude * std::sin(2.0 * std::numbers::pi * s.frequency * t + s.phase);
    }
    double operator()(const Ramp& r) const {
      const double f = r.slope * std::max(0.0, t - r.start);
      if (!r.saturation) return f;
      return r.slope > 0.0 ? std::min(f, *r.saturation) : std::max(f, *r.saturation);
    }
    double operator()(const Table& tab) const {
      const auto& x = tab.times;
      const auto& y = tab.values;
      if (t <= x.front()) return y.front();
      if (t >= x.back()) return y.back();
      // x[i - 1] < t <= x[i]
      const auto i = static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), t) - x.begin());
      const double w = (t - x[i - 1]) / (x[i] - x[i - 1]);
      return (1.0 - w) * y[i - 1] + w * y[i];
    }
  };
  return std::visit(Evaluate{t}, f_);
}

double TimeFunction::derivative(double t) const {
  struct Slope {
    double t;
    double operator()(const Constant&) const { return 0.0; }
    double operator()(const Sine& s) const {
      const double w = 2.0 * std::numbers::pi * s.frequency;
      return s.amplitude * w * std::cos(w * t + s.phase);
    }
    double operator()(const Ramp& r) const {
      if (t < r.start) return 0.0;
      if (r.saturation && std::abs(r.slope * (t - r.start)) >= std::abs(*r.saturation)) return 0.0;
      return r.slope;
    }
    double operator()(const Table& tab) const {
      const auto& x = tab.times;
      const auto& y = tab.values;
      if (t < x.front() || t >= x.back()) return 0.0;
      // x[i - 1] <= t < x[i]
      const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
      return (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
    }
  };
  return std::visit(Slope{t}, f_);
}

double TimeFunction::second_derivative(double t) const {
  if (const auto* s = std::get_if<Sine>(&f_)) {
    const double w = 2.0 * std::numbers::pi * s->frequency;
    return -s->amplitude * w * w * std::sin(w * t + s->phase);
  }
  return 0.0;
}

Vector3 value_at(const TimeFunction3& f, double t) { return {f[0](t), f[1](t), f[2](t)}; }

}  // namespace hamilton
