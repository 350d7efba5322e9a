// The C++ run the Python tests compare with: loads MODEL, takes STEPS steps
// of the model's dt with hamilton::Simulation, and prints, for the initial
// state and after every step, t and every joint coordinate and rate as
// exact hexadecimal floats (%a), one line per state.
// Usage: joint_trace MODEL STEPS

#include <cstdio>
#include <cstdlib>
#include <string>

#include "hamilton/simulation.hpp"
#include "joints/joint_coordinates.hpp"

namespace {

void print_row(const hamilton::Simulation& sim) {
  std::printf("%a", sim.time());
  const auto& cs = sim.system().constraints();
  for (std::size_t c = sim.system().internal_constraint_count(); c < cs.size(); ++c) {
    const hamilton::JointCoordinates* jc = hamilton::joint_coordinates_of(*cs[c]);
    if (!jc || jc->joint_coordinate_count() == 0) continue;
    const hamilton::JointState js = sim.joint_state(cs[c]->name());
    for (int i = 0; i < js.position.size(); ++i)
      std::printf(" %s.%s %a %a", cs[c]->name().c_str(), js.names[std::size_t(i)].c_str(),
                  js.position[i], js.rate[i]);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: joint_trace MODEL STEPS\n");
    return 2;
  }
  try {
    hamilton::Simulation sim = hamilton::Simulation::load(argv[1]);
    const long steps = std::atol(argv[2]);
    print_row(sim);
    for (long k = 0; k < steps; ++k) {
      const hamilton::StepResult r = sim.step();
      if (!r.ok()) {
        std::fprintf(stderr, "joint_trace: %s\n", r.reason.c_str());
        return 1;
      }
      print_row(sim);
    }
  } catch (const hamilton::ModelError& e) {
    std::fprintf(stderr, "joint_trace: %s\n", e.what());
    return 2;
  }
  return 0;
}
