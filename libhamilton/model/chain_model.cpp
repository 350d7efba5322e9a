#include "chain_model.hpp"

#include <cmath>
#include <string>

#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "effects/joint_damper.hpp"
#include "effects/joint_spring.hpp"
#include "effects/spring.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/rotation.hpp"
#include "joints/joint_limit.hpp"
#include "joints/plane_contact.hpp"
#include "joints/revolute_joint.hpp"

namespace hamilton {

Model make_chain_model(int links, const ChainEffects& effects) {
  if (links < 1) throw ModelError("a chain needs at least one link, got " + std::to_string(links));
  constexpr double kMass = 0.1;      // kg
  constexpr double kLength = 0.1;    // m
  constexpr double kRadius = 0.001;  // m, docs/theory.md, scenes: gives the rod an axial inertia
  constexpr double kG = 9.81;        // m/s^2
  Model model;
  model.name = "S3_N" + std::to_string(links);
  model.description =
      "Scene S3 (docs/theory.md): " + std::to_string(links) + "-link chain (make_chain_model)";
  model.source = model.name;

  const double axial = kMass * kRadius * kRadius / 2.0;
  const double transverse = kMass * kLength * kLength / 12.0;
  Matrix3 J = Matrix3::Zero();
  J.diagonal() << axial, transverse, transverse;
  // Hinge frames around -y, as the files give them (axis: [0, -1, 0]).
  const Matrix3 R_hinge = frame_around_axis(Vector3(0, -1, 0));

  std::vector<double> q0, v0;
  std::vector<const Body*> rods;
  for (int k = 1; k <= links; ++k) {
    auto rod = std::make_unique<RigidBody>("rod" + std::to_string(k), kMass,
                                           Vector3(kLength / 2, 0, 0), J);
    Pose X_WB;
    X_WB.p_WBo = Vector3((k - 1) * kLength, 0.0, 0.0);
    rod->set_initial_pose(X_WB);
    const Vector q = rod->coordinates(X_WB);
    const Vector v = rod->rates(X_WB, Vector3::Zero(), Vector3::Zero());
    q0.insert(q0.end(), q.data(), q.data() + q.size());
    v0.insert(v0.end(), v.data(), v.data() + v.size());
    rods.push_back(&model.system.add_body(std::move(rod)));
  }
  for (int k = 1; k <= links; ++k) {
    const Body* parent = k == 1 ? nullptr : rods[static_cast<std::size_t>(k - 2)];
    const FramePlacement X_AF{Vector3(k == 1 ? 0.0 : kLength, 0, 0), R_hinge};
    const FramePlacement X_BM{Vector3::Zero(), R_hinge};
    const Constraint& hinge = model.system.add_constraint(std::make_unique<RevoluteJoint>(
        "hinge" + std::to_string(k), parent, X_AF, rods[static_cast<std::size_t>(k - 1)], X_BM));
    const std::string n = std::to_string(k);
    if (effects.joint_springs)
      model.system.add_potential(
          std::make_unique<JointSpring>("hinge_spring" + n, hinge, 0.01, 0.0));
    if (effects.joint_dampers)
      model.system.add_force(std::make_unique<JointDamper>("hinge_damper" + n, hinge, 1e-4));
    if (k <= effects.stopped_hinges)
      model.system.add_constraint(std::make_unique<JointLimit>(
          "hinge" + n + ".limits", hinge, 0, effects.stop_lower, effects.stop_upper, 0.0));
  }
  if (effects.ground_depth > 0.0)
    for (std::size_t k = 0; k < rods.size(); ++k)
      model.system.add_constraint(std::make_unique<PlaneContact>(
          "ground" + std::to_string(k + 1), *rods[k], Vector3(kLength, 0, 0), 0.0,
          Vector3(0, 0, -effects.ground_depth), Vector3(0, 0, 1), 0.0));
  if (effects.point_springs)
    for (std::size_t k = 1; k < rods.size(); ++k) {
      const std::string name = "spring" + std::to_string(k);
      const Attachment mid_a{rods[k - 1], Vector3(kLength / 2, 0, 0)};
      const Attachment mid_b{rods[k], Vector3(kLength / 2, 0, 0)};
      model.system.add_potential(
          std::make_unique<LinearSpring>(name, PointPair(name, mid_a, mid_b), 10.0, kLength));
    }
  if (effects.gravity)
    model.system.add_potential(std::make_unique<Gravity>("gravity", rods, Vector3(0, 0, -kG)));
  model.system.finalize();

  InitialState& init = model.initial;
  init.state.t = 0.0;
  init.state.q = Eigen::Map<const Vector>(q0.data(), static_cast<Index>(q0.size()));
  init.state.v = Eigen::Map<const Vector>(v0.data(), static_cast<Index>(v0.size()));
  init.position_free.assign(q0.size(), false);
  init.velocity_free.assign(v0.size(), false);
  model.consistency = make_consistent(model.system, init, InconsistentPolicy::Project);

  SimulationSettings& sim = model.simulation;
  sim.scheme = "endpoint";
  sim.dt = 0.001;      // s
  sim.duration = 5.0;  // s, the scene's T
  // E_s = N m g L, rounded to 12 digits as the files give it.
  sim.energy_scale = std::round(links * kMass * kG * kLength * 1e12) / 1e12;
  return model;
}

}  // namespace hamilton
