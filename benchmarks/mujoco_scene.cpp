#include "mujoco_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "bodies/rigid_body.hpp"

namespace hamilton::bench {
namespace {

Matrix3 matrix_of(const mjtNum* rowmajor) {
  Matrix3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = rowmajor[3 * i + j];
  return R;
}

Vector3 vector_of(const mjtNum* v) { return Vector3(v[0], v[1], v[2]); }

void expect_close(double mujoco, double hamilton, double scale, double tolerance,
                  const std::string& what) {
  if (std::abs(mujoco - hamilton) > tolerance * scale) {
    char line[200];
    std::snprintf(line, sizeof line, ": MuJoCo compiled %.17g, libhamilton has %.17g", mujoco,
                  hamilton);
    throw std::runtime_error(what + line);
  }
}

// The MJCF, its errors naming the model file.
MjcfScene translate(const Model& model, const MjcfOptions& options) {
  try {
    return mjcf_from_model(model, options);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(model.source + ": " + e.what());
  }
}

}  // namespace

MujocoScene::MujocoScene(const Model& model, const MjcfOptions& options)
    : scene_(translate(model, options)) {
  // From memory: MuJoCo reads a virtual file (mjVFS is ~2 MB: on the heap).
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "scene.xml";
  auto add = [&](const std::string& name, const std::string& text) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0)
      throw std::runtime_error(model.source + ": MuJoCo's virtual file system is full");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], text.data(), text.size());
  };
  add(file, scene_.xml);
  for (const auto& [name, text] : scene_.includes) add(name, text);
  char error[1000] = "";
  m_ = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(model.source + ": MuJoCo refused its MJCF: " + error);
  d_ = mj_makeData(m_);
  for (const LoopClosure& c : scene_.closures) {
    closure_ids_[0].push_back(c.body_A ? body_id(*c.body_A) : 0);
    closure_ids_[1].push_back(c.body_B ? body_id(*c.body_B) : 0);
  }
  reset();
}

MujocoScene::~MujocoScene() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoScene::reset() {
  mj_resetData(m_, d_);
  std::copy(scene_.qvel0.begin(), scene_.qvel0.end(), d_->qvel);
}

double MujocoScene::energy() {
  mj_forward(m_, d_);
  return d_->energy[0] + d_->energy[1];
}

int MujocoScene::body_id(const Body& body) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, body.name().c_str());
  if (id < 0) throw std::runtime_error("body '" + body.name() + "' is not in the MJCF");
  return id;
}

double MujocoScene::loop_opening() const {
  double worst = 0.0;
  for (std::size_t k = 0; k < scene_.closures.size(); ++k) {
    const int a = closure_ids_[0][k], b = closure_ids_[1][k];
    const Vector3 x_A =
        vector_of(d_->xpos + 3 * a) + matrix_of(d_->xmat + 9 * a) * scene_.closures[k].p_A;
    const Vector3 x_B =
        vector_of(d_->xpos + 3 * b) + matrix_of(d_->xmat + 9 * b) * scene_.closures[k].p_B;
    worst = std::max(worst, (x_A - x_B).norm());
  }
  return worst;
}

void MujocoScene::check_same_parameters(const Model& model, double tolerance) {
  try {
    compare(model, tolerance);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(model.source + ": MuJoCo's model is not libhamilton's: " + e.what());
  }
}

void MujocoScene::compare(const Model& model, double tolerance) {
  reset();
  mj_forward(m_, d_);
  const State& s = model.initial.state;
  double reach = 1.0;  // m: the scale of the positions compared
  for (const auto& b : model.system.bodies())
    reach = std::max(reach, s.q.segment(b->offset(), 3).norm());
  for (const auto& b : model.system.bodies()) {
    const auto& rb = dynamic_cast<const RigidBody&>(*b);
    const int id = body_id(rb);
    const std::string who = "body '" + rb.name() + "' ";
    expect_close(m_->body_mass[id], rb.mass(), rb.mass(), tolerance, who + "mass");
    // Centre of mass, inertia tensor about it and the body frame, all in world.
    const Pose X = body_pose(rb, s.q);
    const Vector3 com = s.q.segment(rb.offset(), 3);
    const Vector3 com_mj = vector_of(d_->xipos + 3 * id);
    const Matrix3 Ri = matrix_of(d_->ximat + 9 * id);
    const Matrix3 J_mj = Ri * vector_of(m_->body_inertia + 3 * id).asDiagonal() * Ri.transpose();
    const Matrix3 J = X.R_WB * rb.inertia() * X.R_WB.transpose();
    const Matrix3 R_mj = matrix_of(d_->xmat + 9 * id);
    for (int i = 0; i < 3; ++i) {
      const std::string axis(1, "xyz"[i]);
      expect_close(com_mj[i], com[i], reach, tolerance, who + "centre of mass " + axis);
      for (int j = 0; j < 3; ++j) {
        const std::string ij = axis + std::string(1, "xyz"[j]);
        expect_close(J_mj(i, j), J(i, j), J.trace(), tolerance, who + "inertia " + ij);
        expect_close(R_mj(i, j), X.R_WB(i, j), 1.0, tolerance, who + "orientation " + ij);
      }
    }
  }
  const double T = model.system.kinetic_energy(s.v), V = model.system.potential_energy(s.q);
  const double scale = std::max({model.simulation.energy_scale, std::abs(T + V), 1e-300});
  expect_close(d_->energy[1], T, scale, tolerance, "kinetic energy at t = 0");
  expect_close(d_->energy[0], V, scale, tolerance, "potential energy at t = 0");
}

}  // namespace hamilton::bench
