#include "effect_components.hpp"

#include <array>
#include <memory>
#include <sstream>
#include <string>

#include "component_registry.hpp"
#include "effects/applied_force.hpp"
#include "effects/applied_torque.hpp"
#include "effects/damper.hpp"
#include "effects/joint_damper.hpp"
#include "effects/joint_spring.hpp"
#include "effects/prescribed_motion.hpp"
#include "effects/spring.hpp"
#include "effects/time_function.hpp"
#include "effects/viscous_drag.hpp"
#include "hamilton/errors.hpp"
#include "joints/surface.hpp"
#include "rigid_components.hpp"

namespace hamilton {

namespace {

double non_negative(const YamlField& f, const char* unit) {
  const double x = f.number();
  if (x < 0.0) {
    std::ostringstream s;
    s << "must be >= 0 (" << unit << "), got " << f.describe();
    f.fail(s.str());
  }
  return x;
}

// A body point in the body frame (default the origin); a body without extent
// (a particle) only has [0, 0, 0].
Vector3 body_point(YamlMap& node, const char* key, const Body& body) {
  auto p = node.optional(key);
  if (!p) return Vector3::Zero();
  const Vector3 point = p->vector3();
  if (!body.has_extent() && point.norm() != 0.0)
    p->fail("body '" + body.name() + "' is a " + std::string(body.type()) +
            " and has no extent: the point must be [0, 0, 0]");
  return point;
}

// ------------------------------------------------------- time functions

// A function map, {function: NAME, ...}. In the vector form (a whole load
// given as one map) the value-like fields (value, amplitude, offset, slope,
// saturation, table values) are 3-vectors, one entry per world component; in
// the scalar form (one component of a load) they are numbers. Times,
// frequency, phase and start are numbers in both.
TimeFunction3 read_function_map(const YamlField& field, bool vector_form) {
  YamlMap map = field.map();
  auto value_of = [vector_form](const YamlField& f) -> Vector3 {
    return vector_form ? f.vector3() : Vector3::Constant(f.number());
  };
  auto value_or = [&](const char* key, const Vector3& fallback) -> Vector3 {
    auto f = map.optional(key);
    return f ? value_of(*f) : fallback;
  };
  auto number_or = [&](const char* key, double fallback) -> double {
    auto f = map.optional(key);
    return f ? f->number() : fallback;
  };
  const std::string kind = map.required("function").choice({"constant", "sine", "ramp", "table"});
  TimeFunction3 out;
  if (kind == "constant") {
    const Vector3 v = value_of(map.required("value"));
    for (int i = 0; i < 3; ++i) out[i] = TimeFunction(TimeFunction::Constant{v[i]});
  } else if (kind == "sine") {
    const Vector3 amplitude = value_of(map.required("amplitude"));
    const YamlField frequency_field = map.required("frequency");  // Hz
    const double frequency = non_negative(frequency_field, "Hz");
    const double phase = number_or("phase", 0.0);  // rad
    const Vector3 offset = value_or("offset", Vector3::Zero());
    for (int i = 0; i < 3; ++i)
      out[i] = TimeFunction(TimeFunction::Sine{amplitude[i], frequency, phase, offset[i]});
  } else if (kind == "ramp") {
    const Vector3 slope = value_of(map.required("slope"));  // per s
    const double start = number_or("start", 0.0);           // s
    auto saturation_field = map.optional("saturation");
    const Vector3 saturation = saturation_field ? value_of(*saturation_field) : Vector3::Zero();
    for (int i = 0; i < 3; ++i) {
      TimeFunction::Ramp r{slope[i], start, std::nullopt};
      // A component with zero slope stays zero and needs no saturation.
      if (saturation_field && slope[i] != 0.0) {
        if (saturation[i] == 0.0 || (saturation[i] > 0.0) != (slope[i] > 0.0)) {
          std::ostringstream s;
          s << "must be non-zero and have the sign of the slope";
          if (vector_form) s << " (component " << i << ")";
          saturation_field->fail(s.str());
        }
        r.saturation = saturation[i];
      }
      out[i] = TimeFunction(r);
    }
  } else {  // table
    const YamlField times_field = map.required("times");
    const std::vector<YamlField> times_list = times_field.list(1);
    std::vector<double> times;
    for (std::size_t k = 0; k < times_list.size(); ++k) {
      times.push_back(times_list[k].number());
      if (k > 0 && !(times[k] > times[k - 1])) {
        std::ostringstream s;
        s << "times must be strictly increasing, but " << times[k] << " follows " << times[k - 1];
        times_list[k].fail(s.str());
      }
    }
    const YamlField values_field = map.required("values");
    const std::vector<YamlField> values_list = values_field.list(1);
    if (values_list.size() != times.size()) {
      std::ostringstream s;
      s << "needs one value per time: " << times.size() << " times, " << values_list.size()
        << " values";
      values_field.fail(s.str());
    }
    std::array<std::vector<double>, 3> values;
    for (const YamlField& entry : values_list) {
      const Vector3 v = value_of(entry);
      for (int i = 0; i < 3; ++i) values[i].push_back(v[i]);
    }
    for (int i = 0; i < 3; ++i) out[i] = TimeFunction(TimeFunction::Table{times, values[i]});
  }
  map.finish();
  return out;
}

// A load `value`: a list of three entries, each a number or a function map
// (scalar form), or one function map (vector form).
TimeFunction3 read_load(const YamlField& field) {
  return located(field, [&]() -> TimeFunction3 {
    if (field.is_map()) return read_function_map(field, true);
    if (!field.is_list() || field.node().size() != 3)
      field.fail(
          "expected a list of 3 entries [x, y, z], each a number or a function map, or one "
          "function map {function: ...}, got " +
          field.describe());
    TimeFunction3 out;
    const std::vector<YamlField> entries = field.list();
    for (std::size_t i = 0; i < 3; ++i)
      out[i] = entries[i].is_map() ? read_function_map(entries[i], false)[0]
                                   : TimeFunction(TimeFunction::Constant{entries[i].number()});
    return out;
  });
}

// --------------------------------------------------- point-to-point ends

// `bodies: [A, B]`, either of which may be `world`, with `point_A` and
// `point_B` in the body frame of each (or in world coordinates for `world`).
PointPair read_ends(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const YamlField bodies = node.required("bodies");
  const std::vector<YamlField> entries = bodies.list(2);
  if (entries.size() != 2)
    bodies.fail("expected two entries [A, B] (body names or 'world'), got " + bodies.describe());
  std::array<Attachment, 2> ends;
  const char* point_keys[] = {"point_A", "point_B"};
  for (std::size_t i = 0; i < 2; ++i) {
    const YamlField& entry = entries[i];
    if (entry.is_word("world")) {
      for (const Body* b : ctx.bodies.all())
        if (b->name() == "world")
          entry.fail("'world' is ambiguous: a body is named 'world'; rename the body");
      if (auto p = node.optional(point_keys[i])) ends[i].point = p->vector3();  // world, m
    } else {
      ends[i].body = &ctx.bodies.get(entry);
      ends[i].point = body_point(node, point_keys[i], *ends[i].body);  // body frame, m
    }
  }
  if (!ends[0].body && !ends[1].body) bodies.fail("both ends are 'world'; one must be a body");
  if (ends[0].body && ends[0].body == ends[1].body)
    bodies.fail("both ends are on body '" + ends[0].body->name() +
                "'; the two ends must be on different bodies (or one in the world)");
  return located(bodies, [&] { return PointPair(name, ends[0], ends[1]); });
}

// ---------------------------------------------------------------- effects

BuiltEffect build_spring(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  PointPair ends = read_ends(node, name, ctx);
  const double k = non_negative(node.required("stiffness"), "N/m");
  // The default rest length, the initial length, needs the consistent initial
  // state, which builders do not see yet: required until the loader offers it.
  const double L0 = non_negative(node.required("rest_length"), "m");
  if (auto d = node.optional("damping"))
    d->fail(
        "a spring cannot carry damping yet (one effect entry builds one component); add a "
        "'damper' effect with the same bodies and points");
  return std::unique_ptr<Potential>(std::make_unique<LinearSpring>(name, std::move(ends), k, L0));
}

BuiltEffect build_damper(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  PointPair ends = read_ends(node, name, ctx);
  const double c = non_negative(node.required("damping"), "N s/m");
  return std::unique_ptr<Force>(std::make_unique<LinearDamper>(name, std::move(ends), c));
}

BuiltEffect build_force(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const Body& body = ctx.bodies.get(node.required("body"));
  const Vector3 point = body_point(node, "point", body);  // body frame, m
  TimeFunction3 f = read_load(node.required("value"));    // N
  return std::unique_ptr<Force>(std::make_unique<AppliedForce>(name, body, point, std::move(f)));
}

BuiltEffect build_torque(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const YamlField body_field = node.required("body");
  const Body& body = ctx.bodies.get(body_field);
  if (!body.has_extent())
    body_field.fail("body '" + body.name() + "' is a " + std::string(body.type()) +
                    ", which has no orientation; a torque needs a rigid body");
  TimeFunction3 tau = read_load(node.required("value"));  // N m
  return std::unique_ptr<Force>(std::make_unique<AppliedTorque>(name, body, std::move(tau)));
}

BuiltEffect build_viscous_drag(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const Body& body = ctx.bodies.get(node.required("body"));
  const Vector3 point = body_point(node, "point", body);  // body frame, m
  const double c = non_negative(node.required("coefficient"), "N s/m");
  return std::unique_ptr<Force>(std::make_unique<ViscousDrag>(name, body, point, c));
}

// `joint: NAME` and, for a joint with several coordinates, `coordinate: NAME`.
struct JointTarget {
  const Constraint& joint;
  int coordinate;
  YamlField where;
};

JointTarget read_joint_target(YamlMap& node, const BuildContext& ctx) {
  const YamlField field = node.required("joint");
  const Constraint& joint = ctx.bodies.joint(field);
  const int i = read_joint_coordinate(node, "coordinate", joint, field);
  return {joint, i, field};
}

BuiltEffect build_joint_spring(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const JointTarget target = read_joint_target(node, ctx);
  const double k = non_negative(node.required("stiffness"), "N m/rad or N/m");
  auto rest = node.optional("rest_position");
  const double theta0 = rest ? rest->number() : 0.0;  // rad or m
  return std::unique_ptr<Potential>(located(target.where, [&] {
    return std::make_unique<JointSpring>(name, target.joint, k, theta0, target.coordinate);
  }));
}

BuiltEffect build_joint_damper(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const JointTarget target = read_joint_target(node, ctx);
  const double c = non_negative(node.required("damping"), "N m s/rad or N s/m");
  return std::unique_ptr<Force>(located(target.where, [&] {
    return std::make_unique<JointDamper>(name, target.joint, c, target.coordinate);
  }));
}

// A joint (listed in `joints:` before it) whose coordinate follows
// `position`: a number or a scalar function map (as one component of a load).
std::unique_ptr<Constraint> build_prescribed_motion(YamlMap& node, const std::string& name,
                                                    const BuildContext& ctx) {
  const JointTarget target = read_joint_target(node, ctx);
  const YamlField position = node.required("position");  // rad or m
  TimeFunction f = located(position, [&]() -> TimeFunction {
    return position.is_map() ? read_function_map(position, false)[0]
                             : TimeFunction(TimeFunction::Constant{position.number()});
  });
  return located(target.where, [&] {
    return std::make_unique<PrescribedMotion>(name, target.joint, std::move(f), target.coordinate);
  });
}

// --------------------------------------------------------------- surfaces

Vector3 vector_or(YamlMap& node, const char* key, const Vector3& fallback) {
  auto f = node.optional(key);
  return f ? f->vector3() : fallback;
}

std::shared_ptr<const Surface> build_ellipsoid(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  const double a = node.required("a").positive_number();              // m
  auto b_field = node.optional("b");
  auto c_field = node.optional("c");
  const double b = b_field ? b_field->positive_number() : a;
  const double c = c_field ? c_field->positive_number() : a;
  return std::make_shared<Quadric>(Quadric::ellipsoid(centre, Vector3(a, b, c)));
}

std::shared_ptr<const Surface> build_sphere(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  const double r = node.required("radius").positive_number();         // m
  return std::make_shared<Quadric>(Quadric::sphere(centre, r));
}

std::shared_ptr<const Surface> build_plane(YamlMap& node, const BuildContext&) {
  const Vector3 point = vector_or(node, "point", Vector3::Zero());  // m
  const YamlField normal = node.required("normal");
  const Vector3 n = normal.vector3();
  if (n.norm() == 0.0) normal.fail("must be a non-zero vector");
  return std::make_shared<Quadric>(Quadric::plane(point, n));
}

std::shared_ptr<const Surface> build_cylinder(YamlMap& node, const BuildContext&) {
  const Vector3 point = vector_or(node, "point", Vector3::Zero());  // m, on the axis
  const YamlField axis = node.required("axis");
  const Vector3 u = axis.vector3();
  if (u.norm() == 0.0) axis.fail("must be a non-zero vector");
  const double r = node.required("radius").positive_number();  // m
  return std::make_shared<Quadric>(Quadric::cylinder(point, u, r));
}

std::shared_ptr<const Surface> build_torus(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  auto axis_field = node.optional("axis");
  const Vector3 u = axis_field ? axis_field->vector3() : Vector3::UnitZ();
  if (axis_field && u.norm() == 0.0) axis_field->fail("must be a non-zero vector");
  const double R = node.required("major_radius").positive_number();  // m
  const YamlField minor = node.required("minor_radius");
  const double r = minor.positive_number();  // m
  if (!(r < R)) {
    std::ostringstream s;
    s << "must be less than major_radius " << R
      << " (a ring torus; horn and spindle tori have singular points), got " << minor.describe();
    minor.fail(s.str());
  }
  return std::make_shared<Torus>(centre, u, R, r);
}

}  // namespace

void register_effect_components(ComponentRegistry& r) {
  r.add_effect("spring", build_spring);
  r.add_effect("damper", build_damper);
  r.add_effect("force", build_force);
  r.add_effect("torque", build_torque);
  r.add_effect("viscous_drag", build_viscous_drag);
  r.add_effect("joint_spring", build_joint_spring);
  r.add_effect("joint_damper", build_joint_damper);
  r.add_joint("prescribed_motion", build_prescribed_motion);
  r.add_surface("ellipsoid", build_ellipsoid);
  r.add_surface("sphere", build_sphere);
  r.add_surface("plane", build_plane);
  r.add_surface("cylinder", build_cylinder);
  r.add_surface("torus", build_torus);
}

}  // namespace hamilton
