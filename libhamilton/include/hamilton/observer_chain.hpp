#pragma once
// Several observers of one run, called in order (simulate() takes one).

#include <vector>

#include "hamilton/simulator.hpp"

namespace hamilton {

class ObserverChain final : public Observer {
 public:
  /// Adds `o` (not owned; nullptr is skipped) to the end of the chain.
  void add(Observer* o) {
    if (o) observers_.push_back(o);
  }
  /// True when no observer was added.
  bool empty() const { return observers_.empty(); }
  void on_start(const System& system, const State& s0) override {
    for (Observer* o : observers_) o->on_start(system, s0);
  }
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override {
    for (Observer* o : observers_) o->on_step(s, sample, m);
  }

 private:
  std::vector<Observer*> observers_;
};

}  // namespace hamilton
