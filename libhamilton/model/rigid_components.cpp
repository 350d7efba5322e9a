#include "rigid_components.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "bodies/rigid_body.hpp"
#include "component_registry.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/rotation.hpp"
#include "joints/cylindrical_joint.hpp"
#include "joints/distance_joint.hpp"
#include "joints/fixed_joint.hpp"
#include "joints/frame_joint.hpp"
#include "joints/in_plane_revolute_joint.hpp"
#include "joints/joint_coupler.hpp"
#include "joints/planar_joint.hpp"
#include "joints/prismatic_joint.hpp"
#include "joints/revolute_joint.hpp"
#include "joints/spherical_joint.hpp"
#include "joints/universal_joint.hpp"

namespace hamilton {

namespace {

// ------------------------------------------------------------ small readers

// A 3x3 matrix as a list of three rows of three numbers.
Matrix3 read_matrix3(const YamlField& field) {
  if (!field.is_list() || field.node().size() != 3)
    field.fail("expected a 3x3 matrix, a list of 3 rows [[a, b, c], [d, e, f], [g, h, i]], got " +
               field.describe());
  Matrix3 M;
  const std::vector<YamlField> rows = field.list();
  for (Index i = 0; i < 3; ++i) {
    const YamlField& row = rows[static_cast<std::size_t>(i)];
    if (!row.is_list() || row.node().size() != 3)
      row.fail("expected a row of 3 numbers, got " + row.describe());
    const std::vector<YamlField> entries = row.list();
    for (Index j = 0; j < 3; ++j) M(i, j) = entries[static_cast<std::size_t>(j)].number();
  }
  return M;
}

// `orientation: {rpy: [r, p, y]} | {axis_angle: {axis: [3], angle: a}} | {matrix: 3x3}`.
Matrix3 read_orientation(const YamlField& field) {
  YamlMap m = field.map();
  auto rpy = m.optional("rpy");
  auto axis_angle = m.optional("axis_angle");
  auto matrix = m.optional("matrix");
  const int given = int(rpy.has_value()) + int(axis_angle.has_value()) + int(matrix.has_value());
  if (given != 1) {
    m.finish();  // an unknown key is the more likely mistake
    field.fail(given == 0 ? "give one of 'rpy', 'axis_angle' or 'matrix'"
                          : "give only one of 'rpy', 'axis_angle' and 'matrix'");
  }
  Matrix3 R;
  if (rpy) {
    const Vector3 a = rpy->vector3();  // rad
    R = rotation_from_rpy(a[0], a[1], a[2]);
  } else if (axis_angle) {
    YamlMap aa = axis_angle->map();
    const YamlField axis_field = aa.required("axis");
    const Vector3 axis = axis_field.vector3();
    const double angle = aa.required("angle").number();  // rad
    aa.finish();
    if (!(axis.norm() > 0.0)) axis_field.fail("the rotation axis must not be zero");
    R = rotation_from_axis_angle(axis, angle);
  } else {
    const Matrix3 M = read_matrix3(*matrix);
    if (!is_rotation(M, 1e-9)) {
      std::ostringstream s;
      s << "not a rotation matrix: max |R^T R - I| = "
        << (M.transpose() * M - Matrix3::Identity()).cwiseAbs().maxCoeff()
        << ", det R = " << M.determinant() << " (need orthonormal rows to 1e-9 and det +1)";
      matrix->fail(s.str());
    }
    R = nearest_rotation(M);  // round-off of the given digits, so the directors are exact
  }
  m.finish();
  return R;
}

// An axis (a frame's z): any nonzero vector.
Vector3 read_axis(const YamlField& field) {
  const Vector3 a = field.vector3();
  if (!(a.norm() > 0.0)) field.fail("an axis must be a nonzero vector");
  return a;
}

// The orientation of a frame map: `orientation:` or `axis:` (its z), not both.
Matrix3 read_frame_orientation(YamlMap& m) {
  auto orientation = m.optional("orientation");
  auto axis = m.optional("axis");
  if (orientation && axis)
    axis->fail("give either 'orientation' or 'axis' (the frame's z axis), not both");
  if (orientation) return read_orientation(*orientation);
  if (axis) return frame_around_axis(read_axis(*axis));
  return Matrix3::Identity();
}

// `frame_A: {position: [3], orientation: ... | axis: [3]}` in the body's frame.
FramePlacement read_frame(const YamlField& field) {
  YamlMap m = field.map();
  FramePlacement X;
  if (auto p = m.optional("position")) X.p_BF = p->vector3();  // m
  X.R_BF = read_frame_orientation(m);
  m.finish();
  return X;
}

// An initial 3-vector whose entries may be `free`, as for a particle.
void read_initial(const YamlField& field, Vector3& values, std::vector<bool>& free,
                  std::vector<std::optional<FieldLocation>>& marks) {
  if (!field.is_list() || field.node().size() != 3)
    field.fail("expected a list of 3 entries [x, y, z], each a number or 'free', got " +
               field.describe());
  const std::vector<YamlField> entries = field.list();
  for (std::size_t i = 0; i < 3; ++i) {
    const YamlField& e = entries[i];
    const Index k = static_cast<Index>(i);
    if (e.is_word("free")) {
      values[k] = 0.0;
      free[i] = true;
      marks[i] = e.location();
      continue;
    }
    values[k] = e.number();
  }
}

// The inertia tensor: {ixx, iyy, izz, ixy, ixz, iyz} (the tensor's entries,
// as URDF gives them) or a symmetric 3x3 list.
Matrix3 read_inertia(const YamlField& field) {
  if (field.is_list()) return read_matrix3(field);
  if (!field.is_map())
    field.fail("expected {ixx, iyy, izz, ixy, ixz, iyz} or a 3x3 matrix, got " + field.describe());
  YamlMap m = field.map();
  const double ixx = m.required("ixx").number();
  const double iyy = m.required("iyy").number();
  const double izz = m.required("izz").number();
  auto entry = [&m](const char* key) {
    auto f = m.optional(key);
    return f ? f->number() : 0.0;
  };
  const double ixy = entry("ixy"), ixz = entry("ixz"), iyz = entry("iyz");
  m.finish();
  Matrix3 J;
  J << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return J;
}

// ------------------------------------------------------------------ bodies

BuiltBody build_rigid_body(YamlMap& node, const std::string& name, const BuildContext&) {
  const double mass = node.required("mass").positive_number();  // kg
  Vector3 c = Vector3::Zero();                                  // body frame, m
  if (auto f = node.optional("centre_of_mass")) c = f->vector3();
  const YamlField inertia_field = node.required("inertia");
  Matrix3 J = read_inertia(inertia_field);  // kg m^2, in the axes below
  // The axes the tensor is given in, as columns in body axes (a CAD tool's
  // principal axes, say): J in body axes is R J R^T.
  if (auto f = node.optional("inertia_axes")) {
    const Matrix3 R = read_orientation(*f);
    J = R * J * R.transpose();
  }
  InertiaReference about = InertiaReference::CentreOfMass;
  if (auto f = node.optional("inertia_about"))
    if (f->choice({"centre_of_mass", "body_origin"}) == "body_origin")
      about = InertiaReference::BodyOrigin;

  Pose X_WB;
  std::vector<bool> p_free(3, false), v_free(3, false);
  std::vector<std::optional<FieldLocation>> p_marks(3), v_marks(3);
  read_initial(node.required("position"), X_WB.p_WBo, p_free, p_marks);  // m, world
  if (auto f = node.optional("orientation")) X_WB.R_WB = read_orientation(*f);
  Vector3 v_WBo = Vector3::Zero();  // m/s, world, of the body frame origin
  if (auto f = node.optional("velocity")) read_initial(*f, v_WBo, v_free, v_marks);
  Vector3 w_WB = Vector3::Zero();  // rad/s, world
  if (auto f = node.optional("angular_velocity")) w_WB = f->vector3();

  auto body = std::make_unique<RigidBody>(name, mass, c, J, about);
  body->set_initial_pose(X_WB);
  BuiltBody out;
  out.position = body->coordinates(X_WB);
  out.velocity = body->rates(X_WB, v_WBo, w_WB);
  out.position_free.resize(12);
  out.velocity_free.resize(12);
  // phi = p + R c and dphi/dt = v + w x R c: a free entry of the origin's
  // position or velocity is the same entry of phi or dphi/dt.
  for (std::size_t i = 0; i < 3; ++i) {
    out.position_free[i] = p_marks[i];
    out.velocity_free[i] = v_marks[i];
  }
  out.body = std::move(body);
  return out;
}

// ------------------------------------------------------------------ joints

// One side of a joint: a body, or the world (nullptr).
const Body* read_side(const YamlField& entry, const BuildContext& ctx) {
  if (entry.is_word("world")) {
    for (const Body* b : ctx.bodies.all())
      if (b->name() == "world")
        entry.fail(
            "'world' names the ground in a joint, but a body is also called 'world'; "
            "rename that body");
    return nullptr;
  }
  return &ctx.bodies.get(entry);
}

struct Sides {
  const Body* A;
  const Body* B;
  YamlField where;  // the `bodies` list, for messages
};

Sides read_bodies(YamlMap& node, const BuildContext& ctx) {
  const YamlField list = node.required("bodies");
  if (!list.is_list() || list.node().size() != 2)
    list.fail("expected a list of two bodies [A, B] (either may be 'world'), got " +
              list.describe());
  const std::vector<YamlField> entries = list.list();
  const Body* A = read_side(entries[0], ctx);
  const Body* B = read_side(entries[1], ctx);
  if (!A && !B) list.fail("both sides are 'world'; at least one must be a body");
  if (A == B) list.fail("a joint needs two different bodies, got '" + A->name() + "' twice");
  return {A, B, list};
}

// The pose a body had in the file, for anchors given in world coordinates.
// A body without extent has its frame at its position (its pose is not needed).
std::optional<Pose> initial_pose(const Body* b, const YamlField& where) {
  if (!b) return Pose{};  // the world
  if (!b->has_extent()) return std::nullopt;
  const auto* rigid = dynamic_cast<const RigidBody*>(b);
  if (!rigid || !rigid->initial_pose())
    where.fail("world coordinates need the initial pose of body '" + b->name() +
               "', which is not known here; give frame_A and frame_B in the bodies' frames");
  return rigid->initial_pose();
}

// A world frame X_WF expressed in a side's body frame: X_BF = X_WB^-1 X_WF.
FramePlacement in_body_frame(const Body* b, const Vector3& p_WF, const Matrix3& R_WF,
                             const YamlField& where) {
  const std::optional<Pose> X_WB = initial_pose(b, where);
  if (!X_WB) return {};  // a particle: its frame is its position
  return {X_WB->R_WB.transpose() * (p_WF - X_WB->p_WBo), X_WB->R_WB.transpose() * R_WF};
}

struct JointFrames {
  const Body* A;
  const Body* B;
  FramePlacement X_AF, X_BM;
};

// Either `frame_A` / `frame_B` (each in its body's frame, default: the body
// frame itself), or `anchor` with `orientation` or `axis`, in world
// coordinates at the initial configuration.
JointFrames read_frames(YamlMap& node, const BuildContext& ctx) {
  const Sides s = read_bodies(node, ctx);
  JointFrames out{s.A, s.B, {}, {}};
  auto frame_A = node.optional("frame_A");
  auto frame_B = node.optional("frame_B");
  auto anchor = node.optional("anchor");
  const bool world_form = anchor || node.has("orientation") || node.has("axis");
  if (world_form && (frame_A || frame_B))
    (frame_A ? *frame_A : *frame_B)
        .fail(
            "give either frame_A/frame_B (in the bodies' frames) or anchor with axis or "
            "orientation (in world coordinates), not both");
  if (!world_form) {
    if (frame_A) out.X_AF = read_frame(*frame_A);
    if (frame_B) out.X_BM = read_frame(*frame_B);
    return out;
  }
  const YamlField anchor_field = anchor ? *anchor : node.required("anchor");  // or: missing
  const Vector3 p_WF = anchor_field.vector3();                                // m, world
  const Matrix3 R_WF = read_frame_orientation(node);
  out.X_AF = in_body_frame(s.A, p_WF, R_WF, anchor_field);
  out.X_BM = in_body_frame(s.B, p_WF, R_WF, anchor_field);
  return out;
}

template <class J>
std::unique_ptr<Constraint> build_frame_joint(YamlMap& node, const std::string& name,
                                              const BuildContext& ctx) {
  const JointFrames f = read_frames(node, ctx);
  return std::make_unique<J>(name, f.A, f.X_AF, f.B, f.X_BM);
}

std::unique_ptr<Constraint> build_distance(YamlMap& node, const std::string& name,
                                           const BuildContext& ctx) {
  const Sides s = read_bodies(node, ctx);
  Vector3 point_A = Vector3::Zero(), point_B = Vector3::Zero();  // body frames, m
  if (auto f = node.optional("point_A")) point_A = f->vector3();
  if (auto f = node.optional("point_B")) point_B = f->vector3();
  double length = 0.0;  // m
  if (auto f = node.optional("length")) {
    length = f->positive_number();
  } else {
    // The initial distance, from the poses the file gave.
    auto world_point = [&](const Body* b, const Vector3& p) {
      const std::optional<Vector3> x = initial_world_point(b, p);
      if (!x)
        s.where.fail(
            "give 'length': the initial distance is known only for rigid bodies and "
            "the world, and body '" +
            b->name() + "' is a " + std::string(b->type()));
      return *x;
    };
    length = (world_point(s.B, point_B) - world_point(s.A, point_A)).norm();
    if (!(length > 0.0))
      s.where.fail(
          "the two points coincide initially, so the default length is 0; give "
          "'length', or use a spherical joint");
  }
  return std::make_unique<DistanceJoint>(name, s.A, point_A, s.B, point_B, length);
}

// `follower` and `leader`: joints listed before this one; `ratio` (default 1)
// and `offset` (default 0, in the follower's unit).
std::unique_ptr<Constraint> build_coupler(YamlMap& node, const std::string& name,
                                          const BuildContext& ctx) {
  const YamlField follower_field = node.required("follower");
  const Constraint& follower = ctx.bodies.joint(follower_field);
  const int fi = read_joint_coordinate(node, "follower_coordinate", follower, follower_field);
  const YamlField leader_field = node.required("leader");
  const Constraint& leader = ctx.bodies.joint(leader_field);
  const int li = read_joint_coordinate(node, "leader_coordinate", leader, leader_field);
  auto ratio_field = node.optional("ratio");
  const double ratio = ratio_field ? ratio_field->number() : 1.0;
  auto offset_field = node.optional("offset");
  const double offset = offset_field ? offset_field->number() : 0.0;  // rad or m
  return std::make_unique<JointCoupler>(name, follower, leader, ratio, offset, fi, li);
}

}  // namespace

std::optional<Vector3> initial_world_point(const Body* b, const Vector3& p) {
  if (!b) return p;
  const auto* rigid = dynamic_cast<const RigidBody*>(b);
  if (!rigid || !rigid->initial_pose()) return std::nullopt;
  return Vector3(rigid->initial_pose()->p_WBo + rigid->initial_pose()->R_WB * p);
}

int read_joint_coordinate(YamlMap& node, const char* key, const Constraint& joint,
                          const YamlField& joint_field) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  const auto* fj = dynamic_cast<const FrameJoint*>(&joint);
  std::vector<std::string> names, usable;
  std::vector<int> usable_index;
  for (int i = 0; jc && i < jc->joint_coordinate_count(); ++i) {
    names.push_back(jc->joint_coordinate_name(i));
    if (fj && fj->coordinate_form(i)) {
      usable.push_back(names.back());
      usable_index.push_back(i);
    }
  }
  const std::string what = "joint '" + joint.name() + "' (" + std::string(joint.type()) + ")";
  if (usable.empty())
    joint_field.fail(what +
                     " has no angle or displacement coordinate to act on; use a revolute, "
                     "prismatic, cylindrical, planar or in_plane_revolute joint");
  if (auto chosen = node.optional(key)) {
    const std::string name = chosen->choice(usable);
    return usable_index[static_cast<std::size_t>(std::find(usable.begin(), usable.end(), name) -
                                                 usable.begin())];
  }
  if (usable.size() > 1) {
    std::string list;
    for (const std::string& n : usable) list += (list.empty() ? "'" : ", '") + n + "'";
    joint_field.fail(what + " has " + std::to_string(usable.size()) + " coordinates (" + list +
                     "); say which with '" + key + "'");
  }
  return usable_index[0];
}

void register_rigid_components(ComponentRegistry& r) {
  r.add_body("rigid_body", build_rigid_body);
  r.add_joint("spherical", build_frame_joint<SphericalJoint>);
  r.add_joint("revolute", build_frame_joint<RevoluteJoint>);
  r.add_joint("in_plane_revolute", build_frame_joint<InPlaneRevolute>);
  r.add_joint("universal", build_frame_joint<UniversalJoint>);
  r.add_joint("prismatic", build_frame_joint<PrismaticJoint>);
  r.add_joint("cylindrical", build_frame_joint<CylindricalJoint>);
  r.add_joint("planar", build_frame_joint<PlanarJoint>);
  r.add_joint("fixed", build_frame_joint<FixedJoint>);
  r.add_joint("distance", build_distance);
  r.add_joint("coupler", build_coupler);
}

}  // namespace hamilton
