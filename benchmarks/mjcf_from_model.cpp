#include "mjcf_from_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "effects/joint_damper.hpp"
#include "joints/fixed_joint.hpp"
#include "joints/hinge_joint.hpp"
#include "joints/in_plane_revolute_joint.hpp"
#include "joints/joint_coordinates.hpp"
#include "joints/joint_coupler.hpp"
#include "joints/prismatic_joint.hpp"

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
    collect_dampers();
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
    if (!scene_.closures.empty() || !couplers_.empty()) {
      out_ << "  <equality>\n";
      for (const LoopClosure& c : scene_.closures) {
        out_ << "    <connect name=\"" << xml_name(c.joint) << "\" body1=\"" << body_name(c.body_A)
             << "\" body2=\"" << body_name(c.body_B) << "\" anchor=\"" << vec(c.p_A) << "\""
             << soft() << "/>\n";
      }
      for (const JointCoupler* c : couplers_) write_coupler(*c);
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
      if (const auto* coupler = dynamic_cast<const JointCoupler*>(&c)) {
        couplers_.push_back(coupler);
        continue;
      }
      const bool hinge = dynamic_cast<const HingeJoint*>(&c) != nullptr;
      const bool slide = dynamic_cast<const PrismaticJoint*>(&c) != nullptr;
      const bool fixed = dynamic_cast<const FixedJoint*>(&c) != nullptr;
      if (!hinge && !slide && !fixed)
        throw std::runtime_error("joint '" + c.name() + "': a " + std::string(c.type()) +
                                 " joint has no MJCF counterpart here (revolute, "
                                 "in_plane_revolute, prismatic, fixed, coupler)");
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
    for (const auto& edges : edges_)
      for (const Edge& e : edges.second) sign_[e.joint] = e.child_is_B ? 1.0 : -1.0;
    for (const JointCoupler* c : couplers_)
      for (const Constraint* j : {&c->follower(), &c->leader()})
        if (!sign_.count(j))
          throw std::runtime_error("joint '" + c->name() + "': couples '" + j->name() +
                                   "', which is no hinge or slide of the MJCF tree");
    scene_.joint_equalities = couplers_.size();
  }

  // solref (and solimp) of MuJoCo's soft equalities.
  std::string soft() const {
    std::ostringstream o;
    o.precision(17);
    o << " solref=\"" << options_.loop_time_constant << ' ' << options_.loop_damping_ratio << '"';
    if (options_.equality_impedance > 0)
      o << " solimp=\"" << options_.equality_impedance << ' ' << options_.equality_impedance
        << " 0.001\"";
    return o.str();
  }

  // follower = ratio leader + offset, in MuJoCo's joint positions measured
  // from the initial state (qpos0 = 0, where the relation holds) and signed
  // by which side of each joint is the child: y = (s_f s_l ratio) x.
  void write_coupler(const JointCoupler& c) {
    const double a1 = sign_.at(&c.follower()) * sign_.at(&c.leader()) * c.ratio();
    out_ << "    <joint name=\"" << xml_name(c.name()) << "\" joint1=\""
         << xml_name(c.follower().name()) << "\" joint2=\"" << xml_name(c.leader().name())
         << "\" polycoef=\"0 " << a1 << " 0 0 0\"" << soft() << "/>\n";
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
    return g;
  }

  void collect_dampers() {
    for (const auto& f : model_.system.forces()) {
      const auto* damper = dynamic_cast<const JointDamper*>(f.get());
      if (!damper || !sign_.count(&damper->joint()))
        throw std::runtime_error("effect '" + f->name() +
                                 "': of the non-conservative forces only joint dampers on a "
                                 "hinge or slide of the MJCF tree are translated");
      damping_[&damper->joint()] += damper->damping();
    }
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
      // Principal axes and moments from Eigen (to round-off): MuJoCo's own
      // decomposition of a fullinertia stops after a few Jacobi sweeps, off
      // by up to 3e-7 of the trace on the Panda's links.
      const Eigen::SelfAdjointEigenSolver<Matrix3> principal(child.inertia());
      Matrix3 axes = principal.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) *= -1.0;
      const Eigen::Quaterniond iquat(axes);
      const Vector3 moments = principal.eigenvalues();
      out << pad << "  <inertial pos=\"" << vec(child.centre_of_mass()) << "\" mass=\""
          << child.mass() << "\" quat=\"" << iquat.w() << ' ' << iquat.x() << ' ' << iquat.y()
          << ' ' << iquat.z() << "\" diaginertia=\"" << vec(moments) << "\"/>\n";
      const bool hinge = dynamic_cast<const HingeJoint*>(e.joint) != nullptr;
      if (hinge || dynamic_cast<const PrismaticJoint*>(e.joint)) {
        // The joint sits at the child's joint frame; its axis is that frame's
        // z, reversed when the child holds frame F (B turns about, or slides
        // along, +z_F). No limits: libhamilton's are dead stops, MuJoCo's soft.
        const FramePlacement& X =
            (e.child_is_B ? e.joint->frame_B() : e.joint->frame_A()).placement();
        const double sign = e.child_is_B ? 1.0 : -1.0;
        const Vector3 axis = sign * X.R_BF.col(2);
        out << pad << "  <joint name=\"" << xml_name(e.joint->name()) << "\" type=\""
            << (hinge ? "hinge" : "slide") << "\" pos=\"" << vec(X.p_BF) << "\" axis=\""
            << vec(axis) << "\" limited=\"false\"";
        if (const auto d = damping_.find(e.joint); d != damping_.end())
          out << " damping=\"" << d->second << '"';
        out << "/>\n";
        if (hinge) {
          const Vector3 axis_W = X_WC.R_WB * axis;
          scene_.qvel0.push_back(
              axis_W.dot(angular_velocity_of(e.child, s) - angular_velocity_of(parent, s)));
        } else {  // the displacement's rate (p_M - p_F is along z_F: no turning term)
          Vector position(1), rate(1);
          joint_coordinates_at(*e.joint, *joint_coordinates_of(*e.joint), s.q, s.v, position, rate);
          scene_.qvel0.push_back(sign * rate[0]);
        }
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
  std::map<const Constraint*, double> sign_;     // the tree's joints: +1 child is B, -1 child is A
  std::map<const Constraint*, double> damping_;  // N m s/rad or N s/m, of the joint dampers
  std::vector<const JointCoupler*> couplers_;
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
