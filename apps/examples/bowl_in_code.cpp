// Example 1: the paper's bowl built in code, stepped under the host's
// control; prints energy, constraint and the normal force from the step
// multiplier next to paper Eq. 8. Usage: bowl_in_code [a (1/m)] [dt (s)]

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bowl_model.hpp"

int main(int argc, char** argv) {
  const double a = argc > 1 ? std::atof(argv[1]) : 0.5;
  const double dt = argc > 2 ? std::atof(argv[2]) : 1e-3;
  try {
    hamilton::Simulation sim = examples::make_bowl_simulation(a, dt);
    std::printf("%8s %12s %12s %12s %12s\n", "t (s)", "dE (rel)", "|g| (m)", "N (N)", "Eq.8 (N)");
    while (sim.time() < 5.0 - 1e-12) {
      const hamilton::Vector3 q1 = sim.state().q;
      const hamilton::StepResult r = sim.step();
      if (!r.ok()) {
        std::fprintf(stderr, "bowl_in_code: step failed: %s\n", r.reason.c_str());
        return 1;
      }
      if (sim.steps() % std::lround(1.0 / dt) != 0) continue;  // print once a second
      const hamilton::Vector3 q2 = sim.state().q;
      // The step's multiplier is the force over the step: compare at its midpoint.
      const double eq8 = examples::normal_force(a, 0.5 * (q1 + q2), (q2 - q1) / dt);
      std::printf("%8.3f %12.3e %12.3e %12.6f %12.6f\n", sim.time(), sim.energy_change(),
                  sim.position_residuals().cwiseAbs().maxCoeff(),
                  sim.reaction("bowl").force_magnitude(), eq8);
    }
  } catch (const hamilton::ModelError& e) {
    std::fprintf(stderr, "bowl_in_code: %s\n", e.what());
    return 2;
  }
  return 0;
}
