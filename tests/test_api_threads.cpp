// Several simulations in parallel threads do not interfere: four runs of
// different models and schemes (including the SUNDIALS CVODE baseline and a
// URDF load, whose parser has process-wide console state) give, bit for
// bit, the trajectories of the same runs done one after the other. Built
// and run under ThreadSanitizer by scripts/ci/tsan.sh.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "hamilton/simulation.hpp"

namespace hamilton {
namespace {

struct Case {
  std::string file;
  std::string scheme;
  double duration;  // s
};

// Every state of the run, concatenated (t, q, v per step).
std::vector<double> trajectory(const Case& c) {
  Model model = load_model(HAMILTON_MODELS_DIR "/" + c.file);
  SimulationOptions o = Simulation::options_of(model);
  o.scheme.name = c.scheme;
  o.dt = 1e-3;
  Simulation sim(std::move(model), o);
  std::vector<double> out;
  while (sim.time() < c.duration - 1e-12) {
    const StepResult r = sim.step();
    if (!r.ok()) {
      ADD_FAILURE() << c.file << ": " << r.reason;
      break;
    }
    const State& s = sim.state();
    out.push_back(s.t);
    out.insert(out.end(), s.q.data(), s.q.data() + s.q.size());
    out.insert(out.end(), s.v.data(), s.v.data() + s.v.size());
  }
  return out;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Threads, FourParallelSimulationsMatchSequentialRunsBitForBit) {
  const std::vector<Case> cases = {
      {"bowl.yaml", "endpoint", 0.3},
      {"bowl.yaml", "cvode", 0.3},
      {"S4_fourbar.yaml", "endpoint", 0.1},  // logs its redundant rows
      {"urdf/double_pendulum.urdf", "endpoint", 0.1},
  };
  std::vector<std::vector<double>> sequential;
  for (const auto& c : cases) sequential.push_back(trajectory(c));

  std::vector<std::vector<double>> parallel(cases.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < cases.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = trajectory(cases[i]); });
  for (auto& t : threads) t.join();

  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_FALSE(sequential[i].empty()) << cases[i].file;
    EXPECT_TRUE(bitwise_equal(sequential[i], parallel[i]))
        << cases[i].file << " (" << cases[i].scheme << ") differs between threads and sequence";
  }
}

}  // namespace
}  // namespace hamilton
