#include "urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/rotation.hpp"
#include "joints/frame.hpp"
#include "magnitude_limits.hpp"
#include "model/component_registry.hpp"
#include "urdf_visuals.hpp"
#include "utf8.hpp"
#include "yaml_reader.hpp"  // read_model_file, closest_match, quoted_list

namespace hamilton {

namespace {

// ------------------------------------------------------------- geometry

// X_AB: frame B in frame A (columns of R are B's axes in A, p is B's origin).
struct Transform {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  Transform operator*(const Transform& b) const { return {R * b.R, p + R * b.p}; }
};

// urdfdom keeps the rpy of an <origin> only as the quaternion it made of it.
Transform to_transform(const urdf::Pose& X) {
  const urdf::Rotation& r = X.rotation;
  const Eigen::Quaterniond quat(r.w, r.x, r.y, r.z);
  return {quat.normalized().toRotationMatrix(), Vector3(X.position.x, X.position.y, X.position.z)};
}

Vector3 to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::string in_quotes(const std::string& name) {
  std::string out = "'";
  out.append(name).append("'");
  return out;
}

// "'a', 'b' and 'c'" from names.
std::string name_list(const std::vector<std::string>& names) { return quoted_list(names); }

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

bool is_one_dof(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

// ------------------------------------------------------ where things are

struct Location {
  int line = 0;  // 1-based; 0: unknown
  int column = 0;
};

// The file, and where each <link> and <joint> element starts in it, so that
// an error about a link or joint can point at it (urdfdom gives no lines).
struct Source {
  std::string file;
  std::map<std::string, Location> links, joints;

  [[noreturn]] void fail(const std::string& reason) const {
    throw ModelFileError(file, 0, 0, "", reason);
  }
  [[noreturn]] void fail_link(const std::string& name, const std::string& reason) const {
    throw ModelFileError(file, at(links, name).line, at(links, name).column,
                         "link " + in_quotes(name), reason);
  }
  [[noreturn]] void fail_joint(const std::string& name, const std::string& reason) const {
    throw ModelFileError(file, at(joints, name).line, at(joints, name).column,
                         "joint " + in_quotes(name), reason);
  }
  int line_of_link(const std::string& name) const { return at(links, name).line; }

 private:
  static Location at(const std::map<std::string, Location>& m, const std::string& name) {
    const auto it = m.find(name);
    return it == m.end() ? Location{} : it->second;
  }
};

// -------------------------------------------- the XML, before urdfdom reads it

struct XmlJoint {
  std::string name, type, parent, child;
  Location at;
};

struct XmlRobot {
  std::vector<std::pair<std::string, Location>> links;  // in file order
  std::vector<XmlJoint> joints;
};

std::string attribute(const TiXmlElement* e, const char* key) {
  const char* v = e ? e->Attribute(key) : nullptr;
  return v ? std::string(v) : std::string();
}

// TinyXML 2.6 steps over a UTF-8 sequence by the length its lead byte
// announces, so a truncated sequence at the end makes it read past the
// string (found by fuzz/fuzz_urdf_loader): only valid UTF-8 is passed on.
void check_utf8(const std::string& xml, const std::string& file) {
  const std::size_t bad = invalid_utf8_offset(xml);
  if (bad == std::string::npos) return;
  int line = 1, column = 1;
  for (std::size_t i = 0; i < bad; ++i) {
    const auto c = static_cast<unsigned char>(xml[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c >> 6) != 0x2) {
      ++column;  // a character, not the continuation of one
    }
  }
  std::ostringstream s;
  s << "not valid UTF-8 (byte 0x" << std::hex << int(static_cast<unsigned char>(xml[bad]))
    << " at byte offset " << std::dec << bad << "): a URDF is UTF-8 text";
  throw ModelFileError(file, line, column, "", s.str());
}

// TinyXML knows the line and column of a syntax error, which urdfdom drops.
// A document type declaration may define entities, whose expansion
// TinyXML does not do (and a loader should not: "billion laughs"); URDF
// has no use for either, so both are refused where they start.
void refuse_declarations(const std::string& xml, const std::string& file) {
  for (const char* what : {"<!DOCTYPE", "<!ENTITY"}) {
    const std::size_t at = xml.find(what);
    if (at == std::string::npos) continue;
    const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
    const std::size_t line_start = xml.rfind('\n', at);
    const int column =
        static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
    throw ModelFileError(
        file, line, column, "",
        std::string(what + 2) + " declarations are not accepted in a URDF (no DTDs, no entities)");
  }
}

XmlRobot read_xml(const std::string& xml, const std::string& file) {
  check_utf8(xml, file);
  refuse_declarations(xml, file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::string reason = "XML syntax error: ";
    reason.append(doc.ErrorDesc());
    throw ModelFileError(file, doc.ErrorRow(), doc.ErrorCol(), "", reason);
  }
  XmlRobot r;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return r;  // urdfdom says what is missing
  // Only the robot's own children: <transmission> also holds <joint name=...>.
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const Location at{e->Row(), e->Column()};
    if (e->ValueStr() == "link") {
      r.links.emplace_back(attribute(e, "name"), at);
    } else if (e->ValueStr() == "joint") {
      r.joints.push_back({attribute(e, "name"), attribute(e, "type"),
                          attribute(e->FirstChildElement("parent"), "link"),
                          attribute(e->FirstChildElement("child"), "link"), at});
    }
  }
  return r;
}

Source index_source(const XmlRobot& r, const std::string& file) {
  Source s{file, {}, {}};
  for (const auto& [name, at] : r.links) s.links.emplace(name, at);
  for (const XmlJoint& j : r.joints) s.joints.emplace(j.name, j.at);
  return s;
}

// urdfdom would say "joint xml is not initialized correctly" after its own
// message; this names the type, the joint and the line, with a suggestion.
void check_joint_types(const XmlRobot& r, const Source& src) {
  static const std::vector<std::string> kTypes = {"revolute", "continuous", "prismatic",
                                                  "fixed",    "floating",   "planar"};
  for (const XmlJoint& j : r.joints) {
    if (j.name.empty()) continue;  // urdfdom reports it
    if (std::find(kTypes.begin(), kTypes.end(), j.type) != kTypes.end()) continue;
    std::string reason =
        j.type.empty() ? std::string("has no type") : "unknown joint type " + in_quotes(j.type);
    if (auto close = closest_match(j.type, kTypes))
      reason.append("; did you mean ").append(in_quotes(*close)).append("?");
    reason.append(" (URDF joint types are ").append(quoted_list(kTypes)).append(")");
    src.fail_joint(j.name, reason);
  }
}

// A URDF is one tree. urdfdom finds two roots, and no root at all, but not a
// link with two parent joints (it keeps the last) nor a loop hanging off a
// tree whose root it did find; walking such a "tree" would never end. When
// names are duplicated, urdfdom's own message is the right one, so this
// check stands aside; a joint naming an unknown link is refused here.
void check_tree(const XmlRobot& r, const Source& src) {
  // A nameless link would make urdfdom link a partial tree before failing,
  // and a loop in that partial tree leaks (found by fuzz/fuzz_urdf_loader).
  for (const auto& [name, at] : r.links)
    if (name.empty())
      throw ModelFileError(src.file, at.line, at.column, "link", "has no name attribute");
  for (const XmlJoint& j : r.joints)
    if (j.name.empty())
      throw ModelFileError(src.file, j.at.line, j.at.column, "joint", "has no name attribute");
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < r.links.size(); ++i)
    if (!index.emplace(r.links[i].first, i).second) return;
  std::set<std::string> joint_names;
  for (const XmlJoint& j : r.joints)
    if (!joint_names.insert(j.name).second) return;
  // urdfdom would say so too, but only after linking the rest of the tree,
  // and a loop among that rest then leaks (found by fuzz/fuzz_urdf_loader).
  std::vector<std::string> link_names;
  for (const auto& l : r.links) link_names.push_back(l.first);
  for (const XmlJoint& j : r.joints)
    for (const auto& [role, link] :
         {std::pair{"parent", &j.parent}, std::pair{"child", &j.child}}) {
      if (index.count(*link)) continue;
      std::string reason = link->empty() ? std::string("has no ") + role + " link"
                                         : std::string("its ") + role + " link " +
                                               in_quotes(*link) + " is not a link of the robot";
      if (auto close = closest_match(*link, link_names))
        reason.append("; did you mean ").append(in_quotes(*close)).append("?");
      src.fail_joint(j.name, reason);
    }

  const std::size_t n = r.links.size();
  std::vector<const XmlJoint*> parent_joint(n, nullptr);
  for (const XmlJoint& j : r.joints) {
    const XmlJoint*& p = parent_joint[index.at(j.child)];
    if (p) {
      std::ostringstream s;
      s << "link " << in_quotes(j.child) << " is already the child of joint " << in_quotes(p->name)
        << " (line " << p->at.line
        << "): a URDF is a tree, every link has one parent joint, so a closed loop cannot be "
           "written in URDF";
      src.fail_joint(j.name, s.str());
    }
    p = &j;
  }
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < n; ++i)
    if (!parent_joint[i]) roots.push_back(i);
  if (roots.size() > 1) {
    const auto& first = r.links[roots[0]];
    const auto& second = r.links[roots[1]];
    std::ostringstream s;
    s << "a second root link (links without a parent joint: " << in_quotes(first.first)
      << " at line " << first.second.line;
    if (roots.size() > 2) s << " and " << roots.size() - 2 << " more";
    s << "): a URDF is one tree; attach " << in_quotes(second.first)
      << " to the robot with a joint (a fixed one if it does not move)";
    src.fail_link(second.first, s.str());
  }
  // With one parent each, a link whose chain of parents does not end at the
  // root lies on (or hangs off) a loop.
  std::vector<char> reaches_root(n, 0);
  for (std::size_t i : roots) reaches_root[i] = 1;
  for (std::size_t start = 0; start < n; ++start) {
    std::vector<std::size_t> path;
    std::size_t k = start;
    while (!reaches_root[k] && path.size() <= n) {
      path.push_back(k);
      k = index.at(parent_joint[k]->parent);
    }
    if (reaches_root[k]) {
      for (std::size_t p : path) reaches_root[p] = 1;
      continue;
    }
    // n + 1 steps without the root: k is on the loop; go round it once.
    std::vector<std::string> loop_links, loop_joints;
    std::size_t m = k;
    const XmlJoint* first = parent_joint[k];
    do {
      loop_links.push_back(r.links[m].first);
      loop_joints.push_back(parent_joint[m]->name);
      if (parent_joint[m]->at.line < first->at.line) first = parent_joint[m];
      m = index.at(parent_joint[m]->parent);
    } while (m != k);
    std::ostringstream s;
    s << "joints " << name_list(loop_joints) << " form a closed loop through links "
      << name_list(loop_links);
    if (roots.empty()) s << ", so the robot has no root link";
    s << ": a URDF is a tree, so a loop cannot be written in URDF";
    src.fail_joint(first->name, s.str());
  }
}

// ------------------------------------------------------------- urdfdom

struct ConsoleMessage {
  console_bridge::LogLevel level;
  std::string text;
};

// urdfdom reports everything, errors included, through console_bridge, whose
// output handler is process-wide. The loader swaps this handler in while it
// parses and collects the messages, so that they reach the user as one
// located line (errors) or through the "hamilton" logger (the rest), never
// raw on the terminal. The handler outlives every parse because console_bridge
// keeps pointing at it as the "previous" handler after the swap back; between
// parses it forwards to the logger.
class ConsoleRouter final : public console_bridge::OutputHandler {
 public:
  // console_bridge calls handlers under its own lock, one message at a time.
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (std::vector<ConsoleMessage>* sink = sink_.load()) {
      sink->push_back({level, text});
      return;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      logger()->error("urdfdom: {}", text);
    else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      logger()->warn("urdfdom: {}", text);
    else
      logger()->debug("urdfdom: {}", text);
  }
  std::atomic<std::vector<ConsoleMessage>*> sink_{nullptr};
};

struct Parsed {
  urdf::ModelInterfaceSharedPtr model;  // null when urdfdom refused the file
  std::vector<ConsoleMessage> messages;
};

Parsed parse_with_urdfdom(const std::string& xml) {
  // The only process-wide state here, forced by console_bridge's design: the
  // lock makes the handler swap of concurrent loads one at a time, and the
  // router is never destroyed (console_bridge may still point at it).
  static std::mutex lock;
  static ConsoleRouter* const router = new ConsoleRouter();
  const std::lock_guard<std::mutex> guard(lock);

  Parsed out;
  // Restores console_bridge however the parse ends.
  struct Swap {
    console_bridge::LogLevel level = console_bridge::getLogLevel();
    explicit Swap(std::vector<ConsoleMessage>* sink) {
      router->sink_ = sink;
      // Warnings and errors are needed whatever level the host chose.
      if (level > console_bridge::CONSOLE_BRIDGE_LOG_WARN)
        console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
      console_bridge::useOutputHandler(router);
    }
    ~Swap() {
      console_bridge::restorePreviousOutputHandler();
      console_bridge::setLogLevel(level);
      router->sink_ = nullptr;
    }
    Swap(const Swap&) = delete;
    Swap& operator=(const Swap&) = delete;
  } swap(&out.messages);
  try {
    out.model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    out.model.reset();
    out.messages.push_back({console_bridge::CONSOLE_BRIDGE_LOG_ERROR, e.what()});
  }
  return out;
}

// One line: urdfdom's messages may hold newlines.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// urdfdom also reports some errors (a number it cannot read) and goes on with
// a default: any error is a failure here.
urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const Source& src) {
  Parsed p = parse_with_urdfdom(xml);
  std::vector<std::string> errors;
  for (const ConsoleMessage& m : p.messages) {
    const std::string text = one_line(m.text);
    if (m.level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (m.level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      logger()->warn("{}: urdfdom: {}", src.file, text);
    else
      logger()->debug("{}: urdfdom: {}", src.file, text);
  }
  if (errors.empty() && p.model) return p.model;
  std::string reason = "urdfdom cannot read the robot: ";
  if (errors.empty()) reason.append("it gave no reason");
  for (std::size_t i = 0; i < errors.size(); ++i) reason.append(i ? "; " : "").append(errors[i]);
  src.fail(reason);
}

// ------------------------------------------------------------- the tree

// A link's mass properties in its own frame.
struct LinkMass {
  double m = 0.0;               // kg; 0: massless (a frame)
  Vector3 c = Vector3::Zero();  // centre of mass, link frame, m
  Matrix3 J = Matrix3::Zero();  // about the centre of mass, link axes, kg m^2
};

// URDF gives the tensor in the inertial frame, whose origin is the centre of
// mass and whose axes are rotated by the <origin rpy>: J_L = R J_I R^T.
LinkMass link_mass(const urdf::Link& link, const Source& src) {
  LinkMass out;
  if (!link.inertial) return out;
  const urdf::Inertial& in = *link.inertial;
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    std::ostringstream s;
    s << "mass must be zero (a massless frame) or positive, got " << in.mass << " kg";
    src.fail_link(link.name, s.str());
  }
  if (in.mass == 0.0) return out;  // a frame: whatever inertia it states carries no mass
  if (const auto problem = magnitude_problem(in.mass, true))
    src.fail_link(link.name, "mass " + *problem);
  Matrix3 J_I;
  J_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!J_I.allFinite()) src.fail_link(link.name, "inertia entries must be finite");
  for (const double x : J_I.reshaped())
    if (const auto problem = magnitude_problem(x, false))
      src.fail_link(link.name, "inertia entry " + *problem);
  const Transform X_LI = to_transform(in.origin);
  out.m = in.mass;
  out.c = X_LI.p;
  out.J = X_LI.R * J_I * X_LI.R.transpose();
  return out;
}

// A body of the model: the links welded together (the world is group 0).
struct Group {
  const urdf::Link* root = nullptr;    // its frame is the body frame; nullptr: the world
  const urdf::Joint* joint = nullptr;  // attaches it to its parent; nullptr: none in the file
  std::vector<std::size_t> links;      // nodes
  RigidBody* body = nullptr;
};
constexpr std::size_t kWorld = 0;

struct Node {
  const urdf::Link* link = nullptr;
  std::size_t group = kWorld;
  Transform X_GL;                   // the link frame in its group's body frame
  Transform X_WL;                   // the link frame in the world at t = 0
  Vector3 v_WLo = Vector3::Zero();  // velocity of the link frame origin, world
  Vector3 w_WL = Vector3::Zero();   // angular velocity, world
  LinkMass mass;
};

// A joint between two groups, frames in their body frames (world: in world).
struct JointPlan {
  std::string name;
  const urdf::Joint* joint = nullptr;  // nullptr: the weld of a massive root
  std::size_t parent = kWorld, child = kWorld;
  Transform X_AF, X_BM;
};

struct Tree {
  std::vector<Node> nodes;
  std::vector<Group> groups;  // [0] is the world
  std::vector<JointPlan> joints;
  std::vector<std::string> merged;  // the fixed joints whose child joined its parent's body
};

// The unit joint axis, in the joint frame.
Vector3 unit_axis(const urdf::Joint& j, const Source& src) {
  const Vector3 a = to_vector(j.axis);
  if (!a.allFinite() || !(a.norm() > 0.0)) {
    std::ostringstream s;
    s << "the axis of a " << type_name(j.type)
      << " joint must be a nonzero vector, got <axis xyz=\"" << a.x() << " " << a.y() << " "
      << a.z() << "\"/>";
    src.fail_joint(j.name, s.str());
  }
  return a.normalized();
}

double option_for(const std::map<std::string, double>& values, const urdf::Joint& j) {
  const auto it = values.find(j.name);
  return it == values.end() ? 0.0 : it->second;
}

// Walks the tree from the root: decides which links share a body, places
// every link at t = 0 from the joint positions (forward kinematics) and
// carries the link velocities down from the joint rates.
Tree build_tree(const urdf::ModelInterface& model, const Source& src, const UrdfOptions& options) {
  Tree t;
  t.groups.emplace_back();  // the world
  const urdf::Link* root = model.getRoot().get();
  Node first;
  first.link = root;
  first.mass = link_mass(*root, src);
  if (first.mass.m > 0.0) {
    // A root with mass is the robot's base: welded to the world where it is.
    Group g;
    g.root = root;
    t.groups.push_back(g);
    first.group = 1;
    t.joints.push_back({"world_weld", nullptr, kWorld, 1, {}, {}});
  }
  t.nodes.push_back(first);
  t.groups[first.group].links.push_back(0);

  std::vector<std::size_t> stack = {0};
  while (!stack.empty()) {
    const std::size_t pi = stack.back();
    stack.pop_back();
    for (const urdf::JointSharedPtr& jp : t.nodes[pi].link->child_joints) {
      const urdf::Joint& j = *jp;
      const Node& parent = t.nodes[pi];
      const urdf::Link* child_link = model.getLink(j.child_link_name).get();
      Node c;
      c.link = child_link;
      c.mass = link_mass(*child_link, src);

      // Forward kinematics: X_WC = X_WP X_PJ X_J(q); the child frame is the
      // joint frame moved by the joint.
      const Transform X_PJ = to_transform(j.parent_to_joint_origin_transform);
      Transform motion;
      Vector3 axis = Vector3::UnitZ();
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
          j.type == urdf::Joint::PRISMATIC || j.type == urdf::Joint::PLANAR)
        axis = unit_axis(j, src);
      const double q = option_for(options.joint_positions, j);
      const double qd = option_for(options.joint_velocities, j);
      if (j.type == urdf::Joint::PRISMATIC)
        motion.p = q * axis;
      else if (is_one_dof(j.type))
        motion.R = rotation_from_axis_angle(axis, q);
      const Transform X_PC = X_PJ * motion;
      c.X_WL = parent.X_WL * X_PC;
      // Rigid transport from the parent's origin, plus the joint's own rate
      // along its axis (in world, R_WC axis: the joint does not turn it).
      const Vector3 axis_W = c.X_WL.R * axis;
      c.w_WL = parent.w_WL;
      c.v_WLo = parent.v_WLo + parent.w_WL.cross(c.X_WL.p - parent.X_WL.p);
      if (j.type == urdf::Joint::PRISMATIC)
        c.v_WLo += qd * axis_W;
      else if (is_one_dof(j.type))
        c.w_WL += qd * axis_W;

      const bool fixed = j.type == urdf::Joint::FIXED;
      const bool into_world = parent.group == kWorld;
      // A massless link cannot be a body; a massive one welded to the world
      // stays a body, held by a weld, so the model keeps all the file's mass.
      const bool merge = fixed && (c.mass.m == 0.0 || (options.merge_fixed_joints && !into_world));
      if (merge) {
        c.group = parent.group;
        c.X_GL = parent.X_GL * X_PC;
        t.merged.push_back(j.name);
      } else {
        Group g;
        g.root = child_link;
        g.joint = &j;
        c.group = t.groups.size();
        t.groups.push_back(g);
        // Frames at the joint origin whose z is the axis: the joint library
        // writes its rows about z, and with the same axes on both sides the
        // joint coordinate (angle, displacement) is the URDF joint position.
        Transform axis_frame;
        if (!fixed) axis_frame.R = frame_around_axis(axis);
        if (j.type != urdf::Joint::FLOATING)
          t.joints.push_back(
              {j.name, &j, parent.group, c.group, parent.X_GL * X_PJ * axis_frame, axis_frame});
      }
      t.groups[c.group].links.push_back(t.nodes.size());
      t.nodes.push_back(c);
      stack.push_back(t.nodes.size() - 1);
    }
  }
  return t;
}

// Options that name joints: each must be a one-degree-of-freedom joint.
void check_joint_options(const urdf::ModelInterface& model, const UrdfOptions& options,
                         const Source& src, const UrdfOptionError& option_error) {
  std::vector<std::string> movable;
  for (const auto& [name, joint] : model.joints_)
    if (is_one_dof(joint->type)) movable.push_back(name);
  auto check = [&](const std::map<std::string, double>& values, const char* field) {
    for (const auto& [name, value] : values) {
      std::ostringstream s;
      const auto it = model.joints_.find(name);
      if (it == model.joints_.end()) {
        s << "no joint " << in_quotes(name) << " in the robot";
        if (auto close = closest_match(name, movable))
          s << "; did you mean " << in_quotes(*close) << "?";
        s << " (joints that take a value: " << (movable.empty() ? "none" : quoted_list(movable))
          << ")";
      } else if (!is_one_dof(it->second->type)) {
        s << "joint " << in_quotes(name) << " is " << type_name(it->second->type)
          << ": only revolute, continuous and prismatic joints take a value";
      } else if (!std::isfinite(value)) {
        s << "the value for joint " << in_quotes(name) << " must be finite, got " << value;
      } else {
        continue;
      }
      if (option_error) option_error(field, name, s.str());
      throw ModelFileError(src.file, 0, 0, field, s.str());
    }
  };
  check(options.joint_positions, "joint_positions");
  check(options.joint_velocities, "joint_velocities");
}

// -------------------------------------------------------------- bodies

// The relative precision of the digits URDF exporters write (5 significant
// digits, "2.636E-05"): a triangle-inequality deficit below it is round-off
// of a (near) flat body, not a wrong tensor.
constexpr double kInertiaDigits = 1e-5;

// A deficit J1 + J2 < J3 (or a lamina, J1 + J2 = J3) within the file's
// digits is repaired by raising the two smaller principal moments until
// J1 + J2 - J3 = kInertiaDigits tr J: the body gets the thickness the digits
// could not show, and the mass matrix stays regular. Larger problems are
// left for the RigidBody constructor to refuse, with its reason.
Matrix3 repair_roundoff(const Matrix3& J, const std::string& link, const std::string& file) {
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(J);
  Vector3 Jp = eig.eigenvalues();  // ascending
  const double trace = Jp.sum();
  if (!(trace > 0.0)) return J;
  const double tol = RigidBody::kInertiaTolerance * trace;
  const double gap = Jp[0] + Jp[1] - Jp[2];
  if (gap > tol || gap < -kInertiaDigits * trace || Jp[0] <= tol) return J;
  const double raise = 0.5 * (kInertiaDigits * trace - gap);
  logger()->warn(
      "{}: link '{}': principal moments {:.8g}, {:.8g}, {:.8g} kg m^2 {} the triangle inequality "
      "J1 + J2 >= J3 by {:.2g} tr J, within the round-off of the file's digits; raised the two "
      "smaller ones by {:.3g} kg m^2 each (J1 + J2 - J3 = {:.0e} tr J)",
      file, link, Jp[0], Jp[1], Jp[2], gap < 0.0 ? "violate" : "only just meet", -gap / trace,
      raise, kInertiaDigits);
  Jp[0] += raise;
  Jp[1] += raise;
  return eig.eigenvectors() * Jp.asDiagonal() * eig.eigenvectors().transpose();
}

// The group's links combined in its body frame: masses add, the centre of
// mass is the mass-weighted mean, and each link's tensor is turned into the
// body axes and moved to the common centre of mass (parallel axes):
//   J = sum_l R_l J_l R_l^T + m_l (|d_l|^2 I - d_l d_l^T),  d_l = c_l - c.
LinkMass combine(const Tree& t, const Group& g) {
  LinkMass out;
  Vector3 moment = Vector3::Zero();
  for (std::size_t i : g.links) {
    const Node& n = t.nodes[i];
    out.m += n.mass.m;
    moment += n.mass.m * (n.X_GL.p + n.X_GL.R * n.mass.c);
  }
  if (!(out.m > 0.0)) return out;
  out.c = moment / out.m;
  for (std::size_t i : g.links) {
    const Node& n = t.nodes[i];
    if (n.mass.m == 0.0) continue;
    const Vector3 d = n.X_GL.p + n.X_GL.R * n.mass.c - out.c;
    out.J += n.X_GL.R * n.mass.J * n.X_GL.R.transpose() +
             n.mass.m * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
  }
  return out;
}

std::vector<std::string> merged_links(const Tree& t, const Group& g) {
  std::vector<std::string> out;
  for (std::size_t i : g.links)
    if (t.nodes[i].link != g.root) out.push_back(t.nodes[i].link->name);
  return out;
}

std::unique_ptr<RigidBody> make_body(const Tree& t, const Group& g, const Source& src) {
  const std::string& name = g.root->name;
  const LinkMass mp = combine(t, g);
  if (!(mp.m > 0.0)) {
    std::ostringstream s;
    s << "has no mass (no <inertial>, or mass 0) but is attached by the "
      << type_name(g.joint->type) << " joint " << in_quotes(g.joint->name)
      << ", so it would be a body of its own: give it mass and inertia, or attach it by a fixed "
         "joint so that it becomes part of "
      << in_quotes(g.joint->parent_link_name);
    src.fail_link(name, s.str());
  }
  const Matrix3 J = repair_roundoff(mp.J, name, src.file);
  try {
    return std::make_unique<RigidBody>(name, mp.m, mp.c, J, InertiaReference::CentreOfMass);
  } catch (const ModelError& e) {
    std::string reason = e.what();
    const std::vector<std::string> merged = merged_links(t, g);
    if (!merged.empty())
      reason.append(" (the body includes the links ")
          .append(quoted_list(merged))
          .append(", merged into it by fixed joints)");
    src.fail_link(name, reason);
  }
}

// Names are unique across bodies, joints and effects in a System, while URDF
// keeps links and joints apart: a joint called like a link gets a suffix.
std::string unique_name(std::set<std::string>& taken, const std::string& wanted,
                        const std::string& suffix, const Source& src, const char* what) {
  std::string name = wanted;
  while (taken.count(name)) name.append(suffix);
  if (name != wanted)
    logger()->info("{}: {} {} is called '{}' in the model: the name is taken", src.file, what,
                   in_quotes(wanted), name);
  taken.insert(name);
  return name;
}

// -------------------------------------------------------------- notices

// A revolute or prismatic joint whose <limit> gives a range (continuous
// joints have none; lower = upper = 0 is URDF's "not given").
// A revolute's stops act on its angle within one turn (joint_limit.hpp), so
// a range of 2 pi or more (the UR5's +-2 pi) has none to enforce.
bool has_position_limits(const urdf::Joint& j) {
  if (!j.limits || !(j.limits->lower < j.limits->upper)) return false;
  if (j.type == urdf::Joint::PRISMATIC) return true;
  return j.type == urdf::Joint::REVOLUTE &&
         j.limits->upper - j.limits->lower < 2.0 * std::numbers::pi;
}

// What the file says that the model does not do, one line each: friction
// and limits, and damping that has no joint damper (switched off, or on a
// joint that has no single coordinate).
void report_unmodelled(const urdf::ModelInterface& model, const Source& src,
                       const UrdfOptions& options) {
  std::vector<std::string> friction, undamped, limits;
  for (const auto& [name, j] : model.joints_) {
    if (j->dynamics && j->dynamics->friction != 0.0) {
      std::ostringstream s;
      s << in_quotes(name) << " (" << j->dynamics->friction << ")";
      friction.push_back(s.str());
    }
    if (j->dynamics && j->dynamics->damping != 0.0 &&
        (!options.joint_damping || !is_one_dof(j->type))) {
      std::ostringstream s;
      s << in_quotes(name) << " (" << j->dynamics->damping << ")";
      undamped.push_back(s.str());
    }
    // lower = upper = 0 is URDF's "no range given": nothing to enforce.
    const bool given = j->limits && !(j->limits->lower == 0.0 && j->limits->upper == 0.0);
    if (given && j->type != urdf::Joint::FIXED && j->type != urdf::Joint::CONTINUOUS &&
        !(options.joint_limits && has_position_limits(*j)))
      limits.push_back(in_quotes(name));
  }
  auto join = [](const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out.append(i ? ", " : "").append(items[i]);
    return out;
  };
  if (!friction.empty())
    logger()->warn(
        "{}: joint friction (<dynamics friction>, a Coulomb force) is not modelled, ignored on: "
        "{}; <dynamics damping> (viscous) is modelled as joint dampers",
        src.file, join(friction));
  if (!undamped.empty())
    logger()->info("{}: joint damping {} on: {}", src.file,
                   options.joint_damping ? "not modelled (the joint has no single coordinate)"
                                         : "switched off",
                   join(undamped));
  if (!limits.empty() && options.joint_limits)
    logger()->warn(
        "{}: joint limits are not enforced on {} (only revolute ranges under 2 pi and prismatic "
        "ones are)",
        src.file, join(limits));
  else if (!limits.empty())
    logger()->info("{}: joint limits switched off (joint_limits: false) on: {}", src.file,
                   join(limits));
}

// A mimic joint without a value of its own starts where its leader puts it,
// q = multiplier q_leader + offset (rate: multiplier qd_leader), so that the
// coupler holds from the start. Chains of mimics are followed.
UrdfOptions with_mimic_values(const urdf::ModelInterface& model, UrdfOptions o) {
  const UrdfOptions given = o;
  for (std::size_t pass = 0; pass < model.joints_.size(); ++pass) {
    bool changed = false;
    for (const auto& [name, j] : model.joints_) {
      if (!j->mimic || given.joint_positions.count(name)) continue;
      const urdf::JointMimic& m = *j->mimic;
      const auto value = [&](const std::map<std::string, double>& values) {
        const auto it = values.find(m.joint_name);
        return it == values.end() ? 0.0 : it->second;
      };
      const double q = m.multiplier * value(o.joint_positions) + m.offset;
      const double qd = given.joint_velocities.count(name)
                            ? given.joint_velocities.at(name)
                            : m.multiplier * value(o.joint_velocities);
      if (o.joint_positions[name] != q || o.joint_velocities[name] != qd) changed = true;
      o.joint_positions[name] = q;
      o.joint_velocities[name] = qd;
    }
    if (!changed) break;
  }
  return o;
}

// The shipped component types, built once.
const ComponentRegistry& builtin_types() {
  static const ComponentRegistry registry = ComponentRegistry::builtin();
  return registry;
}

// <mimic> becomes a coupler joint (one row: follower = multiplier leader +
// offset) and <dynamics damping> a joint damper (with options.joint_damping),
// on the joints the model built, each through the registered type that
// declares it (ComponentType::urdf_mimic, urdf_damping). In the file's order.
void add_joint_elements(const urdf::ModelInterface& model, const XmlRobot& xml, const Source& src,
                        const std::map<std::string, const Constraint*>& built,
                        const UrdfOptions& options, System& system, std::set<std::string>& taken) {
  for (const XmlJoint& x : xml.joints) {
    const auto it = model.joints_.find(x.name);
    if (it == model.joints_.end()) continue;
    const urdf::Joint& j = *it->second;
    const auto self = built.find(j.name);
    try {
      if (j.mimic) {
        const auto leader = built.find(j.mimic->joint_name);
        if (!is_one_dof(j.type) || self == built.end())
          throw ModelError(std::string("a ") + type_name(j.type) +
                           " joint cannot mimic another: only revolute, continuous and prismatic "
                           "joints can");
        if (leader == built.end()) {
          const auto l = model.joints_.find(j.mimic->joint_name);
          throw ModelError("mimics " + in_quotes(j.mimic->joint_name) + ", which " +
                           (l == model.joints_.end()
                                ? std::string("is not a joint of the robot")
                                : std::string("is a ") + type_name(l->second->type) +
                                      " joint without a single coordinate to follow"));
        }
        const ComponentType* coupler = builtin_types().urdf_mimic();
        if (!coupler) throw ModelError("<mimic> is not supported: no joint type builds it");
        const std::string name = unique_name(taken, j.name + "_mimic", "_", src, "coupler");
        system.add_constraint(coupler->urdf_mimic->make(name, *self->second, *leader->second,
                                                        j.mimic->multiplier, j.mimic->offset));
      }
      // A mimic joint follows its leader, whose limits bound it: its own
      // would be rows dependent on the leader's and the coupler's.
      if (options.joint_limits && has_position_limits(j) && !j.mimic && self != built.end()) {
        const ComponentType* stops = builtin_types().coordinate_limits();
        if (!stops) throw ModelError("<limit> is not supported: no joint type builds it");
        const std::string name =
            unique_name(taken, coordinate_limits_name(j.name), "_", src, "limit");
        system.add_constraint(stops->coordinate_limits->make(name, *self->second, j.limits->lower,
                                                             j.limits->upper, 0.0));
      }
      if (options.joint_damping && j.dynamics && j.dynamics->damping != 0.0 && is_one_dof(j.type) &&
          self != built.end()) {
        const ComponentType* damper = builtin_types().urdf_damping();
        if (!damper)
          throw ModelError("<dynamics damping> is not supported: no effect type builds it");
        const std::string name = unique_name(taken, j.name + "_damping", "_", src, "damper");
        system.add_force(damper->urdf_damping->make(name, *self->second, j.dynamics->damping));
      }
    } catch (const ModelError& e) {
      src.fail_joint(j.name, e.what());
    }
  }
}

// -------------------------------------------------------------- the model

// Bodies and joints in the order the file writes them, not urdfdom's
// (alphabetical) order, so that coordinates read like the file. Returns the
// groups that become bodies, in that order.
std::vector<std::size_t> order_like_the_file(Tree& t, const XmlRobot& xml) {
  std::map<std::string, std::size_t> link_order, joint_order;
  for (std::size_t i = 0; i < xml.links.size(); ++i) link_order.emplace(xml.links[i].first, i);
  for (std::size_t i = 0; i < xml.joints.size(); ++i) joint_order.emplace(xml.joints[i].name, i);
  std::vector<std::size_t> bodies;
  for (std::size_t g = 1; g < t.groups.size(); ++g) bodies.push_back(g);
  std::sort(bodies.begin(), bodies.end(), [&](std::size_t a, std::size_t b) {
    return link_order[t.groups[a].root->name] < link_order[t.groups[b].root->name];
  });
  std::stable_sort(t.joints.begin(), t.joints.end(), [&](const JointPlan& a, const JointPlan& b) {
    const std::size_t ia = a.joint ? joint_order[a.name] + 1 : 0;  // the weld first
    const std::size_t ib = b.joint ? joint_order[b.name] + 1 : 0;
    return ia < ib;
  });
  return bodies;
}

// Adds the bodies with their coordinates and rates at t = 0 (the body frame
// is the group's root link frame).
void add_bodies(Tree& t, const std::vector<std::size_t>& order, const Source& src, System& system,
                Vector& q_out, Vector& v_out, std::set<std::string>& taken) {
  std::vector<double> q0, v0;
  for (std::size_t gi : order) {
    Group& g = t.groups[gi];
    std::unique_ptr<RigidBody> body = make_body(t, g, src);
    taken.insert(body->name());
    const Node& root = t.nodes[g.links.front()];
    const Pose X_WB{root.X_WL.p, root.X_WL.R};
    body->set_initial_pose(X_WB);
    const Vector q = body->coordinates(X_WB);
    const Vector v = body->rates(X_WB, root.v_WLo, root.w_WL);
    q0.insert(q0.end(), q.data(), q.data() + q.size());
    v0.insert(v0.end(), v.data(), v.data() + v.size());
    g.body = body.get();
    system.add_body(std::move(body));
  }
  q_out = Eigen::Map<const Vector>(q0.data(), static_cast<Index>(q0.size()));
  v_out = Eigen::Map<const Vector>(v0.data(), static_cast<Index>(v0.size()));
}

// Returns the joints built, by URDF joint name.
std::map<std::string, const Constraint*> add_joints(const Tree& t, const Source& src,
                                                    System& system, std::set<std::string>& taken) {
  std::map<std::string, const Constraint*> built;
  for (const JointPlan& p : t.joints) {
    const std::string name = unique_name(taken, p.name, "_joint", src, "joint");
    const Body* A = t.groups[p.parent].body;  // nullptr: the world
    const Body* B = t.groups[p.child].body;
    const FramePlacement X_AF{p.X_AF.p, p.X_AF.R}, X_BM{p.X_BM.p, p.X_BM.R};
    const int type = p.joint ? p.joint->type : urdf::Joint::FIXED;
    try {
      // The registered joint type that declares this URDF type (its UrdfMapping).
      const ComponentType* joint_type = builtin_types().urdf_joint(type_name(type));
      if (!joint_type)
        throw ModelError(std::string("joint type '") + type_name(type) + "' is not supported");
      const Constraint& added =
          system.add_constraint(joint_type->urdf->make(name, A, X_AF, B, X_BM));
      if (p.joint) built.emplace(p.joint->name, &added);
    } catch (const ModelError& e) {
      if (!p.joint) src.fail_link(t.groups[p.child].root->name, e.what());
      src.fail_joint(p.name, e.what());
    }
  }
  return built;
}

Model build(const std::string& xml, const std::string& file, const UrdfOptions& options) {
  Model model;
  model.source = file;
  const UrdfRobot robot = add_urdf_robot(model.system, xml, file, options);
  model.name = robot.name.empty() ? std::filesystem::path(file).stem().string() : robot.name;
  model.description = "imported from the URDF robot " + in_quotes(robot.name);
  model.initial.state.t = 0.0;
  model.initial.state.q = robot.q0;
  model.initial.state.v = robot.v0;
  model.geometry = robot.geometry;
  try {
    model.system.finalize();
  } catch (const ModelError& e) {
    throw ModelFileError(file, 0, 0, "", e.what());
  }

  // Forward kinematics put every frame pair together, so this only removes
  // round-off; a larger move would be a mapping error worth seeing.
  try {
    model.consistency = make_consistent(model.system, model.initial, InconsistentPolicy::Project);
  } catch (const ModelError& e) {
    throw ModelFileError(file, 0, 0, "", e.what());
  }
  const ConsistencyReport& r = model.consistency;
  if (r.position_moved > 1e-9 || r.velocity_moved > 1e-9)
    logger()->warn(
        "{}: initial conditions moved onto the constraints: positions by up to {:.3g} m, "
        "velocities by up to {:.3g} m/s{}",
        file, r.position_moved, r.velocity_moved, r.where_moved());
  if (options.gravity)
    model.simulation.energy_scale =
        gravity_energy_scale(model.system, model.initial.state, options.g, robot.root_origin);
  return model;
}

}  // namespace

UrdfRobot add_urdf_robot(System& system, const std::string& xml, const std::string& file,
                         const UrdfOptions& options, const UrdfOptionError& option_error) {
  const XmlRobot xml_robot = read_xml(xml, file);
  const Source src = index_source(xml_robot, file);
  check_joint_types(xml_robot, src);
  check_tree(xml_robot, src);
  const urdf::ModelInterfaceSharedPtr urdf_model = parse(xml, src);
  const urdf::ModelInterface& robot = *urdf_model;
  check_joint_options(robot, options, src, option_error);
  if (!options.g.allFinite())
    throw ModelFileError(file, 0, 0, "g", "the acceleration of gravity must be finite");

  Tree t = build_tree(robot, src, with_mimic_values(robot, options));
  const std::vector<std::size_t> body_groups = order_like_the_file(t, xml_robot);
  if (body_groups.empty())
    src.fail("no link has mass, so there is nothing to simulate (massless links are frames)");

  UrdfRobot out;
  out.name = robot.getName();
  std::set<std::string> taken;
  for (const auto& b : system.bodies()) taken.insert(b->name());
  for (const auto& c : system.constraints()) taken.insert(c->name());
  const std::set<std::string> before = taken;
  add_bodies(t, body_groups, src, system, out.q0, out.v0, taken);
  const std::map<std::string, const Constraint*> built = add_joints(t, src, system, taken);
  add_joint_elements(robot, xml_robot, src, built, options, system, taken);
  if (options.gravity) {
    std::vector<const Body*> all;
    for (const auto& b : system.bodies()) all.push_back(b.get());
    const std::string name = unique_name(taken, "gravity", "_effect", src, "effect");
    system.add_potential(std::make_unique<Gravity>(name, all, options.g));
  }
  for (const std::string& name : taken)
    if (!before.count(name)) out.names.push_back(name);
  for (const Node& n : t.nodes)
    if (n.group != kWorld && t.groups[n.group].root != n.link)
      out.merged_links.emplace(n.link->name, t.groups[n.group].root->name);
    else if (n.group == kWorld)
      out.merged_links.emplace(n.link->name, "world");
  out.root_origin = t.nodes.front().X_WL.p;
  for (const Node& n : t.nodes) {
    const std::string body = n.group == kWorld ? "world" : t.groups[n.group].body->name();
    for (Visual& v : urdf_link_visuals(*n.link, n.X_GL.R, n.X_GL.p, file))
      out.geometry.visuals[body].push_back(std::move(v));
  }

  if (!t.merged.empty())
    logger()->info("{}: merged {} fixed joints{}: {}", file, t.merged.size(),
                   options.merge_fixed_joints ? "" : " of massless links", quoted_list(t.merged));
  report_unmodelled(robot, src, options);
  return out;
}

double gravity_energy_scale(const System& system, const State& s, const Vector3& g,
                            const Vector3& origin) {
  double reach = 0.0, weight = 0.0;
  for (const auto& b : system.bodies()) {
    const Vector3 c =
        b->point_map(b->centre_of_mass()) * s.q.segment(b->offset(), b->coordinate_count());
    reach = std::max(reach, (c - origin).norm());
    weight += b->mass() * g.norm();
  }
  return weight * reach;
}

Model load_urdf_model(const std::string& path, const UrdfOptions& options) {
  return load_urdf_model_from_string(read_model_file(path), path, options);
}

Model load_urdf_model_from_string(const std::string& xml, const std::string& display_name,
                                  const UrdfOptions& options) {
  return build(xml, display_name, options);
}

}  // namespace hamilton
