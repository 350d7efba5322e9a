#include "default_visuals.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "bodies/rigid_body.hpp"
#include "hamilton/body_pose.hpp"
#include "joints/frame_joint.hpp"

namespace hamilton::viewer {

namespace {

int body_index(const System& system, const Body* b) {
  if (!b) return -1;
  const auto& all = system.bodies();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].get() == b) return static_cast<int>(i);
  return -1;
}

// The inertia-equivalent box: principal axes (columns, ascending moments)
// and edge lengths, a_k^2 = 6 (I_j + I_l - I_k) / m.
struct InertiaBox {
  Matrix3 axes = Matrix3::Identity();
  Vector3 edges = Vector3::Zero();
};

InertiaBox inertia_box(const RigidBody& b) {
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(b.inertia());
  const Vector3 I = eig.eigenvalues();
  InertiaBox box;
  box.axes = eig.eigenvectors();
  if (box.axes.determinant() < 0.0) box.axes.col(2) = -box.axes.col(2);
  for (int k = 0; k < 3; ++k)
    box.edges[k] = std::sqrt(std::max(0.0, 6.0 * (I.sum() - 2.0 * I[k]) / b.mass()));
  return box;
}

// Body-frame points where joints hold the body.
std::vector<Vector3> joint_points(const Body& body, const System& system) {
  std::vector<Vector3> out;
  for (const auto& c : system.constraints()) {
    const auto* j = dynamic_cast<const FrameJoint*>(c.get());
    if (!j) continue;
    if (j->frame_A().body() == &body) out.push_back(j->frame_A().placement().p_BF);
    if (j->frame_B().body() == &body) out.push_back(j->frame_B().placement().p_BF);
  }
  return out;
}

Visual box_visual(const InertiaBox& box, const Vector3& centre, double scale) {
  Visual v;
  v.shape = Visual::Shape::Box;
  v.size = box.edges.cwiseMax(0.01 * scale);
  v.p_BV = centre;
  v.R_BV = box.axes;
  return v;
}

}  // namespace

double scene_scale(const System& system, const State& s0) {
  Eigen::AlignedBox3d box;
  double far = 0.0, own = 0.0;
  auto add = [&](const Vector3& p) {
    box.extend(p);
    far = std::max(far, p.norm());
  };
  for (const auto& b : system.bodies()) {
    const BodyPose X = body_pose(*b, s0.q);
    add(X.position);
    add(X.position + X.R * b->centre_of_mass());
    for (const Vector3& p : joint_points(*b, system)) add(X.position + X.R * p);
    if (const auto* r = dynamic_cast<const RigidBody*>(b.get()))
      own = std::max(own, inertia_box(*r).edges.maxCoeff());
  }
  const double extent = box.isEmpty() ? 0.0 : box.diagonal().norm();
  return std::max({extent, 0.5 * far, own, 0.1});
}

Colour body_colour(std::size_t i) {
  static const Colour kPalette[] = {{0.90, 0.45, 0.10, 1}, {0.20, 0.45, 0.80, 1},
                                    {0.30, 0.65, 0.30, 1}, {0.75, 0.25, 0.55, 1},
                                    {0.55, 0.45, 0.30, 1}, {0.20, 0.65, 0.70, 1}};
  return kPalette[i % (sizeof kPalette / sizeof *kPalette)];
}

std::vector<Visual> default_visuals(const Body& body, const System& system, double scale) {
  const auto* rigid = dynamic_cast<const RigidBody*>(&body);
  if (!rigid) {
    Visual v;
    v.shape = Visual::Shape::Sphere;
    v.size.x() = 0.05 * scale;
    return {v};
  }
  const InertiaBox box = inertia_box(*rigid);
  const Vector3 c = rigid->centre_of_mass();
  const Vector3 e = box.edges;
  int longest = 0;
  e.maxCoeff(&longest);
  Vector3 rest = e;
  rest[longest] = 0.0;
  if (!(e[longest] > 2.5 * rest.maxCoeff())) return {box_visual(box, c, scale)};

  // A rod: its axis through the centre of mass, spanning the joint points.
  const Vector3 axis = box.axes.col(longest);
  double lo = -0.5 * e[longest], hi = 0.5 * e[longest];
  const std::vector<Vector3> points = joint_points(body, system);
  if (points.size() >= 2) {
    lo = hi = 0.0;
    for (const Vector3& p : points) {
      lo = std::min(lo, (p - c).dot(axis));
      hi = std::max(hi, (p - c).dot(axis));
    }
  }
  Visual v;
  v.shape = Visual::Shape::Capsule;
  const double length = std::max(hi - lo, 0.02 * scale);
  v.size.x() = std::clamp(0.5 * rest.maxCoeff(), 0.012 * scale, 0.15 * length);
  v.size.y() = length;
  v.p_BV = c + 0.5 * (lo + hi) * axis;
  // The visual's z along the axis: a rotation taking e_z to `axis`.
  v.R_BV = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis).toRotationMatrix();
  return {v};
}

Visual placeholder_box(const Body& body, const System& system, const Visual& mesh, double scale) {
  std::vector<Vector3> points = joint_points(body, system);
  points.push_back(body.centre_of_mass());
  Visual v;
  const auto* rigid = dynamic_cast<const RigidBody*>(&body);
  if (points.size() < 2 && rigid) {
    v = box_visual(inertia_box(*rigid), rigid->centre_of_mass(), scale);
  } else {
    Eigen::AlignedBox3d box;
    for (const Vector3& p : points) box.extend(p);
    v.shape = Visual::Shape::Box;
    v.size = box.sizes() + Vector3::Constant(0.06 * scale);
    v.p_BV = box.center();
  }
  v.colour = mesh.colour;
  return v;
}

std::vector<JointMarker> joint_markers(const System& system) {
  std::vector<JointMarker> out;
  for (const auto& c : system.constraints()) {
    const auto* j = dynamic_cast<const FrameJoint*>(c.get());
    if (!j) continue;
    const Frame& f = j->frame_B().on_world() ? j->frame_A() : j->frame_B();
    JointMarker m;
    m.name = j->name();
    m.body = body_index(system, f.body());
    m.p = f.placement().p_BF;
    m.R = f.placement().R_BF;
    out.push_back(m);
  }
  return out;
}

}  // namespace hamilton::viewer
