#include "sweep_record.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msim {

namespace {

double pick(const hamilton::Vector3& v, int component) {
  return component == 3 ? v.norm() : v[component];
}

bool above(const SweepQuantity& q, double x) {
  using R = SweepQuantity::Reduce;
  return q.reduce == R::FirstAbove      ? x > q.threshold
         : q.reduce == R::FirstBelow    ? x < q.threshold
         : q.reduce == R::FirstAbsAbove ? std::abs(x) > q.threshold
                                        : false;
}

}  // namespace

SweepRecorder::SweepRecorder(const hamilton::Simulation& sim,
                             const std::vector<SweepQuantity>& quantities)
    : sim_(sim) {
  using S = SweepQuantity::Signal;
  for (const SweepQuantity& q : quantities) {
    Track k{&q};
    try {
      if (q.signal == S::JointCoordinate || q.signal == S::JointRate) {
        const hamilton::JointState js = sim.joint_state(q.target);
        if (!q.coordinate.empty()) {
          k.coordinate = -1;
          for (std::size_t i = 0; i < js.names.size(); ++i)
            if (js.names[i] == q.coordinate) k.coordinate = static_cast<int>(i);
          if (k.coordinate < 0) {
            std::string names;
            for (const std::string& n : js.names) names += (names.empty() ? "'" : ", '") + n + "'";
            throw hamilton::ModelError("joint '" + q.target + "' has no coordinate '" +
                                       q.coordinate + "' (it has " + names + ")");
          }
        }
        k.angle = q.signal == S::JointCoordinate &&
                  js.names[static_cast<std::size_t>(k.coordinate)].rfind("angle", 0) == 0;
      }
      k.raw = k.value = read(k);
    } catch (const hamilton::ModelError& e) {
      q.where.fail(e.what());
    }
    k.t = sim.time();
    k.result = k.value;
    k.crossed = above(q, k.value);
    if (k.crossed) k.result = k.t;
    tracks_.push_back(k);
  }
}

double SweepRecorder::read(const Track& k) const {
  using S = SweepQuantity::Signal;
  const SweepQuantity& q = *k.q;
  switch (q.signal) {
    case S::JointCoordinate: return sim_.joint_state(q.target).position[k.coordinate];
    case S::JointRate: return sim_.joint_state(q.target).rate[k.coordinate];
    case S::BodyPosition: return pick(sim_.body_state(q.target).position, q.component);
    case S::BodyVelocity: return pick(sim_.body_state(q.target).velocity, q.component);
    case S::Force: return pick(sim_.reaction(q.target).force, q.component);
    case S::Torque: return pick(sim_.reaction(q.target).torque, q.component);
  }
  return 0.0;
}

void SweepRecorder::sample(Track& k, double t) {
  using R = SweepQuantity::Reduce;
  const double raw = read(k);
  double x = raw;
  if (k.angle) x = k.value + std::remainder(raw - k.raw, 2.0 * M_PI);
  const SweepQuantity& q = *k.q;
  switch (q.reduce) {
    case R::End: k.result = x; break;
    case R::Max: k.result = std::max(k.result, x); break;
    case R::Min: k.result = std::min(k.result, x); break;
    case R::MaxAbs: k.result = std::max(std::abs(k.result), std::abs(x)); break;
    default:
      if (!k.crossed && above(q, x)) {
        // Linear interpolation between the samples on either side.
        const double level =
            q.reduce == R::FirstAbsAbove ? std::copysign(q.threshold, x) : q.threshold;
        const double s = x != k.value ? (level - k.value) / (x - k.value) : 1.0;
        k.result = k.t + std::clamp(s, 0.0, 1.0) * (t - k.t);
        k.crossed = true;
      }
  }
  k.raw = raw;
  k.value = x;
  k.t = t;
}

void SweepRecorder::on_step(const hamilton::State& s, const hamilton::Sample&,
                            const hamilton::MetricsAccumulator& m) {
  metrics_ = &m;
  for (Track& k : tracks_) sample(k, s.t);
}

std::vector<double> SweepRecorder::values() const {
  using R = SweepQuantity::Reduce;
  std::vector<double> out;
  for (const Track& k : tracks_) {
    const R r = k.q->reduce;
    const bool first_time = r == R::FirstAbove || r == R::FirstBelow || r == R::FirstAbsAbove;
    out.push_back(first_time && !k.crossed ? std::numeric_limits<double>::quiet_NaN()
                  : r == R::MaxAbs         ? std::abs(k.result)
                                           : k.result);
  }
  return out;
}

}  // namespace msim
