#pragma once
// A libhamilton model in MuJoCo: its MJCF (mjcf_from_model.hpp) compiled by
// MuJoCo, and the check that what MuJoCo compiled is the same system:
// every body's mass, principal moments, centre of mass and orientation at
// t = 0, and the kinetic and potential energy of the initial state, read
// back from mjModel / mjData against the libhamilton model.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "mjcf_from_model.hpp"

namespace hamilton::bench {

class MujocoScene {
 public:
  /// Compiles the scene; throws std::runtime_error with MuJoCo's message.
  MujocoScene(const Model& model, const MjcfOptions& options);
  ~MujocoScene();
  MujocoScene(const MujocoScene&) = delete;
  MujocoScene& operator=(const MujocoScene&) = delete;

  mjModel* model() { return m_; }
  mjData* data() { return d_; }
  const mjData* data() const { return d_; }
  const MjcfScene& mjcf() const { return scene_; }

  /// qpos = 0 (the initial configuration), qvel = the initial rates, t = 0.
  void reset();
  /// mj_forward at the current state, then d->energy[0] + d->energy[1] (J).
  double energy();
  /// Largest |p_A - p_B| of the loop closures at the last mj_forward (m).
  double loop_opening() const;
  /// The MuJoCo body id of a libhamilton body.
  int body_id(const Body& body) const;

  /// Throws std::runtime_error naming the first quantity (body, field) that
  /// differs between MuJoCo's compiled model and `model` by more than
  /// `tolerance` relative.
  void check_same_parameters(const Model& model, double tolerance);

 private:
  void compare(const Model& model, double tolerance);

  MjcfScene scene_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> closure_ids_[2];  // MuJoCo body ids of each closure (-1: world)
};

}  // namespace hamilton::bench
