#include "mjcf_from_model.hpp"

#include <Eigen/Geometry>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "joints/fixed_joint.hpp"
#include "joints/hinge_joint.hpp"
#include "joints/in_plane_revolute_joint.hpp"

namespace hamilton::bench {
namespace {

const RigidBody& rigid(const Body& body) {
  const auto* rb = dynamic_cast<const RigidBody*>(&body);
  if (!rb)
    throw std::runtime_error("body '" + body.name() + "': a " + std::string(body.type()) +
                             " has no MJCF counterpart here (rigid bodies only)");
  return *rb;
}

Vector3 angular_velocity_of(const Body* body, const State& s) {
  if (!body) return Vector3::Zero();
  const int o = body->offset();
  return RigidBody::angular_velocity(s.q.segment(o, 12), s.v.segment(o, 12));
}

Pose pose_of(const Body* body, const VectorView& q) { return body ? body_pose(*body, q) : Pose{}; }

std::string xml_name(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// One tree edge: the joint that carries `child` from its parent.
struct Edge {
  const FrameJoint* joint = nullptr;
  const Body* child = nullptr;
  bool child_is_B = true;  // the child holds the joint's frame M (else F)
};

class Writer {
 public:
  Writer(const Model& model, const MjcfOptions& options) : model_(model), options_(options) {
    out_.precision(17);
  }

  MjcfScene write() {
    span_tree();
    const Vector3 g = gravity();
    out_ << "<mujoco model=\"" << xml_name(model_.name) << "\">\n"
         << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         << "  <option timestep=\"" << model_.simulation.dt << "\" gravity=\"" << vec(g)
         << "\" integrator=\"" << options_.integrator << "\">\n"
         << "    <flag contact=\"disable\" energy=\"enable\"/>\n"
         << "  </option>\n"
         << "  <worldbody>\n";
    write_children(nullptr, 2, out_);
    out_ << "  </worldbody>\n";
    if (!scene_.closures.empty()) {
      out_ << "  <equality>\n";
      for (const LoopClosure& c : scene_.closures) {
        out_ << "    <connect name=\"" << xml_name(c.joint) << "\" body1=\"" << body_name(c.body_A)
             << "\" body2=\"" << body_name(c.body_B) << "\" anchor=\"" << vec(c.p_A)
             << "\" solref=\"" << options_.loop_time_constant << ' ' << options_.loop_damping_ratio
             << "\"/>\n";
      }
      out_ << "  </equality>\n";
    }
    out_ << "</mujoco>\n";
    scene_.xml = out_.str();
    return scene_;
  }

 private:
  // From the world outwards, sweeping the joints in declaration order until
  // a sweep reaches no new body: the first joint that reaches a body carries
  // it; a hinge between two bodies already reached closes a loop.
  void span_tree() {
    const System& sys = model_.system;
    for (const auto& b : sys.bodies()) rigid(*b);
    std::map<const Body*, bool> reached{{nullptr, true}};
    std::vector<const FrameJoint*> joints;
    for (std::size_t i = sys.internal_constraint_count(); i < sys.constraints().size(); ++i) {
      const Constraint& c = *sys.constraints()[i];
      const bool hinge = dynamic_cast<const HingeJoint*>(&c) != nullptr;
      const bool fixed = dynamic_cast<const FixedJoint*>(&c) != nullptr;
      if (!hinge && !fixed)
        throw std::runtime_error("joint '" + c.name() + "': a " + std::string(c.type()) +
                                 " joint has no MJCF counterpart here (revolute, "
                                 "in_plane_revolute, fixed)");
      joints.push_back(static_cast<const FrameJoint*>(&c));
    }
    std::vector<bool> used(joints.size(), false);
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t j = 0; j < joints.size(); ++j) {
        if (used[j]) continue;
        const Body* a = joints[j]->frame_A().body();
        const Body* b = joints[j]->frame_B().body();
        if (reached[a] == reached[b]) continue;
        const bool child_is_B = reached[a];
        const Body* child = child_is_B ? b : a;
        edges_[child_is_B ? a : b].push_back({joints[j], child, child_is_B});
        reached[child] = used[j] = grew = true;
      }
    }
    for (const auto& b : sys.bodies())
      if (!reached[b.get()])
        throw std::runtime_error("body '" + b->name() +
                                 "': not joined to the world (free bodies are not translated)");
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (used[j]) continue;
      if (!dynamic_cast<const InPlaneRevolute*>(joints[j]))
        throw std::runtime_error("joint '" + joints[j]->name() +
                                 "': only an in_plane_revolute may close a loop here (MuJoCo's "
                                 "connect equality holds a point, not an axis)");
      scene_.closures.push_back({joints[j]->name(), joints[j]->frame_A().body(),
                                 joints[j]->frame_B().body(), joints[j]->frame_A().placement().p_BF,
                                 joints[j]->frame_B().placement().p_BF});
    }
  }

  Vector3 gravity() const {
    const System& sys = model_.system;
    Vector3 g = Vector3::Zero();
    for (const auto& p : sys.potentials()) {
      const auto* gr = dynamic_cast<const Gravity*>(p.get());
      if (!gr || gr->local_size() != sys.coordinate_count())
        throw std::runtime_error("effect '" + p->name() + "': only gravity on every body " +
                                 "has an MJCF counterpart here");
      g += gr->acceleration();
    }
    if (!sys.forces().empty())
      throw std::runtime_error("effect '" + sys.forces().front()->name() +
                               "': non-conservative forces are not translated");
    return g;
  }

  // MuJoCo's XML parser (tinyxml2) refuses elements nested more than 100
  // deep, a chain of 100 bodies. An <include>d file is parsed as a document
  // of its own and its elements inserted where the include stands, so a
  // deeper subtree goes to a file of its own.
  static constexpr int kMaxDepth = 64;

  void write_children(const Body* parent, int depth, std::ostream& out) {
    const State& s = model_.initial.state;
    const Pose X_WP = pose_of(parent, s.q);
    for (const Edge& e : edges_[parent]) {
      const RigidBody& child = rigid(*e.child);
      const Pose X_WC = pose_of(e.child, s.q);
      const Matrix3 R_PC = X_WP.R_WB.transpose() * X_WC.R_WB;
      const Vector3 p_PC = X_WP.R_WB.transpose() * (X_WC.p_WBo - X_WP.p_WBo);
      const Eigen::Quaterniond quat(R_PC);
      const std::string pad(2 * depth, ' ');
      out << pad << "<body name=\"" << xml_name(child.name()) << "\" pos=\"" << vec(p_PC)
          << "\" quat=\"" << quat.w() << ' ' << quat.x() << ' ' << quat.y() << ' ' << quat.z()
          << "\">\n";
      const Matrix3& J = child.inertia();
      out << pad << "  <inertial pos=\"" << vec(child.centre_of_mass()) << "\" mass=\""
          << child.mass() << "\" fullinertia=\"" << J(0, 0) << ' ' << J(1, 1) << ' ' << J(2, 2)
          << ' ' << J(0, 1) << ' ' << J(0, 2) << ' ' << J(1, 2) << "\"/>\n";
      if (dynamic_cast<const HingeJoint*>(e.joint)) {
        // The hinge sits at the child's joint frame; its axis is that frame's
        // z, reversed when the child holds frame F (B turns about +z_F).
        const FramePlacement& X =
            (e.child_is_B ? e.joint->frame_B() : e.joint->frame_A()).placement();
        const Vector3 axis = (e.child_is_B ? 1.0 : -1.0) * X.R_BF.col(2);
        out << pad << "  <joint name=\"" << xml_name(e.joint->name()) << "\" type=\"hinge\" pos=\""
            << vec(X.p_BF) << "\" axis=\"" << vec(axis) << "\"/>\n";
        const Vector3 axis_W = X_WC.R_WB * axis;
        scene_.qvel0.push_back(
            axis_W.dot(angular_velocity_of(e.child, s) - angular_velocity_of(parent, s)));
      }
      if (depth + 1 < kMaxDepth) {
        write_children(e.child, depth + 1, out);
      } else if (!edges_[e.child].empty()) {
        const std::string file = "part" + std::to_string(scene_.includes.size() + 1) + ".xml";
        scene_.includes.emplace_back(file, std::string());
        const std::size_t slot = scene_.includes.size() - 1;
        std::ostringstream part;
        part.precision(17);
        part << "<mujoco>\n";
        write_children(e.child, 1, part);
        part << "</mujoco>\n";
        scene_.includes[slot].second = part.str();
        out << pad << "  <include file=\"" << file << "\"/>\n";
      }
      out << pad << "</body>\n";
    }
  }

  std::string vec(const Vector3& v) const {
    std::ostringstream o;
    o.precision(17);
    o << v.x() << ' ' << v.y() << ' ' << v.z();
    return o.str();
  }
  static std::string body_name(const Body* b) { return b ? xml_name(b->name()) : "world"; }

  const Model& model_;
  const MjcfOptions& options_;
  std::map<const Body*, std::vector<Edge>> edges_;
  MjcfScene scene_;
  std::ostringstream out_;
};

}  // namespace

Pose body_pose(const Body& body, const VectorView& q) {
  const RigidBody& rb = rigid(body);
  const auto qb = q.segment(body.offset(), 12);
  Pose X;
  X.R_WB = RigidBody::orientation(qb);
  X.p_WBo = rb.origin_position(qb);
  return X;
}

MjcfScene mjcf_from_model(const Model& model, const MjcfOptions& options) {
  return Writer(model, options).write();
}

}  // namespace hamilton::bench
