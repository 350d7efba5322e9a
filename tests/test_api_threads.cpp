// Several simulations in parallel threads do not interfere: four runs of
// different models and schemes (including the SUNDIALS CVODE baseline and a
// URDF load, whose parser has process-wide console state) give, bit for
// bit, the trajectories of the same runs done one after the other. Built
// and run under ThreadSanitizer by scripts/ci/tsan.sh.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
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

namespace hamilton {
namespace {

// A host cancels a long run from another thread through the cancel flag
// (SimulationOptions::cancel): run() ends before a step, with status
// Interrupted, every step it took whole (the time is on the dt grid), and a
// second run() after clearing the flag goes on from there.
TEST(Threads, CancelFlagSetFromAnotherThreadStopsRunAtAStepBoundary) {
  std::atomic<bool> cancel{false};
  Model model = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SimulationOptions o = Simulation::options_of(model);
  o.cancel = &cancel;
  Simulation sim(std::move(model), o);
  std::thread host([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancel.store(true);
  });
  const RunResult r = sim.run(1e6);  // 10^9 steps: only the flag ends it
  host.join();
  EXPECT_EQ(r.last.status, StepStatus::Interrupted);
  EXPECT_THAT(r.last.reason, ::testing::HasSubstr("interrupted at t = "));
  EXPECT_GT(r.steps, 0);
  EXPECT_EQ(sim.steps(), r.steps);
  EXPECT_EQ(sim.time(), static_cast<double>(r.steps) * 1e-3);  // from the index
  cancel = false;
  const RunResult more = sim.run(sim.time() + 0.01);
  EXPECT_TRUE(more.completed()) << more.last.reason;
  EXPECT_EQ(more.steps, 10);
}

// The same through simulate() (RunOptions::cancel), as the command line uses it.
TEST(Threads, CancelFlagStopsSimulate) {
  std::atomic<bool> cancel{false};
  Model model = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  std::unique_ptr<Scheme> scheme = make_scheme(model.system, SchemeSpec{});
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 1e6;
  o.cancel = &cancel;
  std::thread host([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancel.store(true);
  });
  const RunSummary s = simulate(model.system, *scheme, model.initial.state, o);
  host.join();
  ASSERT_TRUE(s.failure.has_value());
  EXPECT_FALSE(s.completed);
  EXPECT_EQ(s.failure->status, StepStatus::Interrupted);
  EXPECT_EQ(s.failure->step, s.steps + 1);
  EXPECT_EQ(scheme->state().t, static_cast<double>(s.steps) * 1e-3);
}

}  // namespace
}  // namespace hamilton
