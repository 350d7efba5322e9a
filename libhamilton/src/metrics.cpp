#include "hamilton/metrics.hpp"

#include <cmath>

#include "hamilton/logging.hpp"

namespace hamilton {

void SeriesStats::add(double x) {
  ++count;
  sum_squares += x * x;
  max_abs = std::max(max_abs, std::abs(x));
  if (!std::isfinite(x)) max_abs = x;
  final = x;
}
double SeriesStats::rms() const { return count ? std::sqrt(sum_squares / double(count)) : 0.0; }
double SeriesStats::norm() const { return std::sqrt(sum_squares); }

MetricsAccumulator::MetricsAccumulator(const System& system, double energy_scale)
    : system_(system),
      projector_(system),
      requested_scale_(energy_scale),
      g_(system.constraint_count()),
      gv_(system.constraint_count()) {}

void MetricsAccumulator::start(const State& s0, const EnergyAccount* account) {
  E0_ = system_.energy(s0.q, s0.v);
  account0_ = account ? *account : EnergyAccount{};
  work_ = {};
  if (!account) {
    meter_ = StepWorkMeter(system_);
    last_ = s0;
  }
  E0p_ = system_.energy(s0.q, projector_.project(s0));
  scale_ = requested_scale_;
  if (!(scale_ > 0.0)) {
    scale_ = std::abs(E0_);
    if (!(scale_ > 0.0)) {
      logger()->warn(
          "initial energy is zero: energy changes are reported in J (scale 1 J); "
          "state an energy_scale in the model");
      scale_ = 1.0;
    }
  }
  energy_ = energy_projected_ = position_ = velocity_ = balance_ = {};
  first_exceed_.reset();
}

Sample MetricsAccumulator::measure(const State& s) {
  Sample out;
  out.energy = system_.energy(s.q, s.v);
  out.energy_change = (out.energy - E0_) / scale_;
  out.energy_projected_change = (system_.energy(s.q, projector_.project(s)) - E0p_) / scale_;
  if (system_.constraint_count() > 0) {
    system_.constraints(s.q, s.t, g_);
    gv_ = projector_.velocity_residual();  // G v + g_t, computed by project() above
    out.position_error = g_.cwiseAbs().maxCoeff();
    out.velocity_error = gv_.cwiseAbs().maxCoeff();
  }
  return out;
}

Sample MetricsAccumulator::observe(const State& s, const EnergyAccount* account) {
  Sample out = measure(s);
  if (account) {
    work_.dissipated = account->dissipated - account0_.dissipated;
    work_.supplied = account->supplied - account0_.supplied;
  } else if (!meter_.empty()) {
    // The interval since the last sample as one step (exact for one plain
    // endpoint step per sample, an estimate for other schemes).
    dq_ = s.q - last_.q;
    meter_.add_step(last_.q, dq_, last_.t, s.t - last_.t, s.lambda, Vector(), work_);
    last_ = s;
  }
  out.dissipated = work_.dissipated;
  out.supplied = work_.supplied;
  out.balance = (out.energy - E0_ + work_.dissipated - work_.supplied) / scale_;
  energy_.add(out.energy_change);
  energy_projected_.add(out.energy_projected_change);
  position_.add(out.position_error);
  velocity_.add(out.velocity_error);
  balance_.add(out.balance);
  if (!first_exceed_ && !(std::abs(out.balance) <= kEnergyGrowthThreshold)) first_exceed_ = s.t;
  return out;
}

}  // namespace hamilton
