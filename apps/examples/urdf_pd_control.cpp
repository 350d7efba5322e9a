// Example 2: a URDF model loaded and stepped with a joint torque from a PD
// controller in the loop. The torque reaches the model through an InputLoad
// (hamilton/input_load.hpp), added to the loaded, finalized system before
// the simulation starts; the controller reads the joint's angle and rate
// with joint_state() and sets the torque before every step.
// Usage: urdf_pd_control [model.urdf] [joint] [target (rad)] [kp (N m/rad)] [kd (N m s/rad)]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hamilton/input_load.hpp"
#include "hamilton/simulation.hpp"
#include "joints/revolute_joint.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "models/urdf/double_pendulum.urdf";
  const std::string joint = argc > 2 ? argv[2] : "joint1";
  const double target = argc > 3 ? std::atof(argv[3]) : 0.5;  // rad
  const double kp = argc > 4 ? std::atof(argv[4]) : 20.0;     // N m / rad
  const double kd = argc > 5 ? std::atof(argv[5]) : 1.0;      // N m s / rad
  try {
    hamilton::Model model = hamilton::load_model(path);
    // The joint's two sides: the torque acts on the child (B) and, opposite,
    // on the parent (A), about the hinge axis z of the joint frame.
    const auto* hinge =
        dynamic_cast<const hamilton::RevoluteJoint*>(model.system.find_constraint(joint));
    if (!hinge) {
      std::fprintf(stderr, "urdf_pd_control: %s: no revolute joint '%s'\n", path.c_str(),
                   joint.c_str());
      return 2;
    }
    const hamilton::Body* child = hinge->frame_B().body();
    const hamilton::Body* parent = hinge->frame_A().body();  // nullptr: the world
    auto& on_child = static_cast<hamilton::InputLoad&>(
        model.system.add_force(std::make_unique<hamilton::InputLoad>(joint + ".motor", *child)));
    hamilton::InputLoad* on_parent = nullptr;
    if (parent)
      on_parent = &static_cast<hamilton::InputLoad&>(model.system.add_force(
          std::make_unique<hamilton::InputLoad>(joint + ".motor_reaction", *parent)));

    hamilton::Simulation sim(std::move(model));
    const double dt = sim.options().dt;
    std::printf("%8s %12s %12s %12s\n", "t (s)", "angle (rad)", "rate (rad/s)", "tau (N m)");
    while (sim.time() < 3.0 - 1e-12) {
      const hamilton::JointState js = sim.joint_state(joint);
      const double tau = -kp * (js.position[0] - target) - kd * js.rate[0];
      // The hinge axis in world: z of the joint frame (reaction axes).
      const hamilton::Vector3 axis = sim.reaction(joint).axes.col(2);
      on_child.set(hamilton::Vector3::Zero(), tau * axis);
      if (on_parent) on_parent->set(hamilton::Vector3::Zero(), -tau * axis);
      const hamilton::StepResult r = sim.step();
      if (!r.ok()) {
        std::fprintf(stderr, "urdf_pd_control: step failed: %s\n", r.reason.c_str());
        return 1;
      }
      if (sim.steps() % std::lround(0.25 / dt) == 0)
        std::printf("%8.3f %12.6f %12.6f %12.6f\n", sim.time(), js.position[0], js.rate[0], tau);
    }
    const double final_angle = sim.joint_state(joint).position[0];
    std::printf("final angle %.4f rad, target %.4f rad\n", final_angle, target);
  } catch (const hamilton::ModelError& e) {
    std::fprintf(stderr, "urdf_pd_control: %s\n", e.what());
    return 2;
  }
  return 0;
}
