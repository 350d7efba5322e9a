#pragma once
// A model run through its contact scheme with the discrete energy tracked
// after every step: the largest change from the start and the largest rise
// of one step (contacts, limits and friction tests).

#include <algorithm>
#include <cmath>
#include <vector>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton::testing {

// The discrete energy after every step, and the largest rise of one step.
struct EnergyTrack final : Observer {
  const System* system = nullptr;
  Observer* next = nullptr;
  double last = 0.0, largest_rise = -1e300, initial = 0.0, largest_change = 0.0;
  void on_start(const System& s, const State& x) override {
    system = &s;
    last = initial = s.energy(x.q, x.v);
    if (next) next->on_start(s, x);
  }
  void on_step(const State& x, const Sample& sample, const MetricsAccumulator& m) override {
    const double e = system->energy(x.q, x.v);
    largest_rise = std::max(largest_rise, e - last);
    largest_change = std::max(largest_change, std::abs(e - initial));
    last = e;
    if (next) next->on_step(x, sample, m);
  }
};

struct ContactRun {
  RunSummary summary;
  double max_energy_change = 0.0;    // J, max |E - E0| over the step ends
  double largest_rise = 0.0;         // J, the largest energy gain of one step
  double final_energy_change = 0.0;  // J, E(end) - E0
  std::vector<ImpactEvent> events;
  State end;
};

inline ContactRun run(const Model& model, double duration, double dt,
                      Observer* observer = nullptr) {
  SchemeSpec spec;
  auto scheme = make_scheme(model.system, spec);
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  ContactRun r;
  EnergyTrack energy;
  energy.next = observer;
  r.summary = simulate(model.system, *scheme, model.initial.state, o, &energy);
  r.max_energy_change = energy.largest_change;
  r.largest_rise = energy.largest_rise;
  r.final_energy_change = energy.last - energy.initial;
  r.events = scheme->contacts()->events;
  r.end = scheme->state();
  return r;
}

}  // namespace hamilton::testing
