// Example 3: a parameter sweep over the bowl's a and the step size, run in
// parallel threads (one Simulation per run; nothing is shared), writing a
// CSV. Usage: bowl_sweep [out.csv] [threads]

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bowl_model.hpp"

namespace {

struct Run {
  double a = 0.0, dt = 0.0;  // 1/m, s
  bool ok = false;
  std::string reason;
  double max_energy_change = 0.0;               // relative
  double max_constraint = 0.0;                  // m
  double max_normal_error = 0.0;                // N, |reaction - Eq. 8| at step midpoints
  double min_normal = 1e300, max_normal = 0.0;  // N
};

void simulate(Run& run) {
  hamilton::Simulation sim = examples::make_bowl_simulation(run.a, run.dt);
  while (sim.time() < 5.0 - 1e-12) {
    const hamilton::Vector3 q1 = sim.state().q;
    const hamilton::StepResult r = sim.step();
    if (!r.ok()) {
      run.reason = r.reason;
      return;
    }
    const hamilton::Vector3 q2 = sim.state().q;
    const double N = sim.reaction("bowl").force_magnitude();
    const double eq8 = examples::normal_force(run.a, 0.5 * (q1 + q2), (q2 - q1) / run.dt);
    run.max_energy_change = std::max(run.max_energy_change, std::abs(sim.energy_change()));
    run.max_constraint =
        std::max(run.max_constraint, sim.position_residuals().cwiseAbs().maxCoeff());
    run.max_normal_error = std::max(run.max_normal_error, std::abs(N - eq8));
    run.min_normal = std::min(run.min_normal, N);
    run.max_normal = std::max(run.max_normal, N);
  }
  run.ok = true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "bowl_sweep.csv";
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 4;
  std::vector<Run> runs;
  for (double a : {0.25, 0.5, 1.0})
    for (double dt : {0.004, 0.002, 0.001}) {
      Run r;
      r.a = a;
      r.dt = dt;
      runs.push_back(r);
    }

  // Each worker takes the next run; results go to the run's own slot.
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < runs.size();) simulate(runs[i]);
    });
  for (auto& t : pool) t.join();

  std::ofstream csv(out);
  if (!csv) {
    std::fprintf(stderr, "bowl_sweep: cannot write '%s'\n", out.c_str());
    return 2;
  }
  csv << "a_per_m,dt_s,completed,max_energy_change,max_constraint_m,max_normal_force_error_N,"
         "min_normal_force_N,max_normal_force_N,reason\n";
  csv.precision(6);
  int failed = 0;
  for (const Run& r : runs) {
    csv << r.a << ',' << r.dt << ',' << (r.ok ? 1 : 0) << ',' << r.max_energy_change << ','
        << r.max_constraint << ',' << r.max_normal_error << ',' << r.min_normal << ','
        << r.max_normal << ',' << '"' << r.reason << '"' << '\n';
    failed += r.ok ? 0 : 1;
  }
  std::printf("bowl_sweep: %zu runs on %d threads, %d failed; wrote %s\n", runs.size(), threads,
              failed, out.c_str());
  return failed ? 1 : 0;
}
