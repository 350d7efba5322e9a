#include "component_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "bodies/particle.hpp"
#include "effect_components.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "joints/point_on_surface.hpp"
#include "rigid_components.hpp"

namespace hamilton {

namespace {

// An initial position or velocity [x, y, z]: each entry a number or `free`.
void read_initial(const YamlField& field, Vector& values,
                  std::vector<std::optional<FieldLocation>>& free) {
  if (!field.is_list() || field.node().size() != 3)
    field.fail("expected a list of 3 entries [x, y, z], each a number or 'free', got " +
               field.describe());
  const std::vector<YamlField> entries = field.list();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const YamlField& e = entries[i];
    const Index k = static_cast<Index>(i);
    if (e.is_word("free")) {
      values[k] = 0.0;
      free[i] = e.location();
      continue;
    }
    double parsed = 0.0;
    if (!e.node().IsScalar() || !YAML::convert<double>::decode(e.node(), parsed))
      e.fail("expected a number or 'free', got " + e.describe());
    values[k] = e.number();  // also rejects quoted numbers and NaN/inf
  }
}

// ------------------------------------------------------------------ bodies

BuiltBody build_particle(YamlMap& node, const std::string& name, const BuildContext&) {
  const double mass = node.required("mass").positive_number();  // kg
  BuiltBody out;
  out.body = std::make_unique<Particle>(name, mass);
  out.position = Vector::Zero(3);
  out.velocity = Vector::Zero(3);
  out.position_free.resize(3);
  out.velocity_free.resize(3);
  read_initial(node.required("position"), out.position, out.position_free);  // m
  if (auto v = node.optional("velocity")) read_initial(*v, out.velocity, out.velocity_free);
  return out;
}

// ------------------------------------------------------------------ joints

std::unique_ptr<Constraint> build_point_on_surface(YamlMap& node, const std::string& name,
                                                   const BuildContext& ctx) {
  const Body& body = ctx.bodies.get(node.required("body"));
  Vector3 point = Vector3::Zero();  // body frame, m
  if (auto p = node.optional("point")) {
    point = p->vector3();
    if (!body.has_extent() && point.norm() != 0.0)
      p->fail("body '" + body.name() + "' is a " + std::string(body.type()) +
              " and has no extent: the point must be [0, 0, 0]");
  }
  auto surface = ctx.registry.build_surface(node.required("surface"), ctx);
  return std::make_unique<PointOnSurface>(name, body, point, std::move(surface));
}

// ---------------------------------------------------------------- surfaces

std::shared_ptr<const Surface> build_paraboloid(YamlMap& node, const BuildContext&) {
  const double a = node.required("a").number();  // 1/m
  auto b_field = node.optional("b");
  const double b = b_field ? b_field->number() : a;
  return std::make_shared<Paraboloid>(a, b);
}

// ----------------------------------------------------------------- effects

BuiltEffect build_gravity(YamlMap& node, const std::string& name, const BuildContext& ctx) {
  const Vector3 g = node.required("acceleration").vector3();  // m/s^2
  std::vector<const Body*> bodies;
  if (auto listed = node.optional("bodies")) {
    for (const YamlField& entry : listed->list(1)) {
      const Body* b = &ctx.bodies.get(entry);
      if (std::find(bodies.begin(), bodies.end(), b) != bodies.end())
        entry.fail("body '" + b->name() + "' is listed twice");
      bodies.push_back(b);
    }
  } else {
    bodies = ctx.bodies.all();
  }
  return std::unique_ptr<Potential>(std::make_unique<Gravity>(name, std::move(bodies), g));
}

}  // namespace

// -------------------------------------------------------------- BodyLookup

namespace {
// At most 20 of them: an error line about a model of 100,000 bodies stays a line.
std::string some_of(const std::vector<std::string>& names) {
  if (names.size() <= 20) return quoted_list(names);
  const std::vector<std::string> first(names.begin(), names.begin() + 20);
  return quoted_list(first) + " and " + std::to_string(names.size() - 20) + " more";
}
}  // namespace

const Body& BodyLookup::get(const YamlField& name) const {
  const std::string wanted = name.string();
  const auto& bodies = system_.bodies();
  for (; bodies_indexed_ < bodies.size(); ++bodies_indexed_)
    body_index_.emplace(bodies[bodies_indexed_]->name(), bodies[bodies_indexed_].get());
  if (const auto it = body_index_.find(wanted); it != body_index_.end()) return *it->second;
  if (const auto it = missing_.find(wanted); it != missing_.end()) name.fail(it->second);
  std::vector<std::string> known;
  for (const auto& b : system_.bodies()) known.push_back(b->name());
  std::string reason = "unknown body '";
  reason.append(wanted).append("'");
  if (const auto hint = closest_match(wanted, known))
    reason.append("; did you mean '").append(*hint).append("'?");
  reason.append(" (known bodies: ").append(some_of(known)).append(")");
  name.fail(reason);
}

std::vector<const Body*> BodyLookup::all() const {
  std::vector<const Body*> out;
  for (const auto& b : system_.bodies()) out.push_back(b.get());
  return out;
}

const Constraint& BodyLookup::joint(const YamlField& name) const {
  const std::string wanted = name.string();
  const auto& joints = system_.constraints();
  for (; joints_indexed_ < joints.size(); ++joints_indexed_)
    joint_index_.emplace(joints[joints_indexed_]->name(), joints[joints_indexed_].get());
  if (const auto it = joint_index_.find(wanted); it != joint_index_.end()) return *it->second;
  std::vector<std::string> known;
  for (const auto& c : joints) known.push_back(c->name());
  std::string reason = "unknown joint '";
  reason.append(wanted).append("'");
  if (const auto hint = closest_match(wanted, known))
    reason.append("; did you mean '").append(*hint).append("'?");
  reason.append(known.empty() ? std::string(" (no joints are listed before it)")
                              : " (joints listed before it: " + some_of(known) + ")");
  name.fail(reason);
}

// ------------------------------------------------------- ComponentRegistry

template <class Builder>
void ComponentRegistry::Table<Builder>::add(std::string type, Builder builder) {
  for (const auto& e : entries)
    if (e.first == type)
      throw std::logic_error("ComponentRegistry: " + std::string(kind) + " type '" + type +
                             "' registered twice");
  entries.emplace_back(std::move(type), std::move(builder));
}

template <class Builder>
const Builder& ComponentRegistry::Table<Builder>::find(const YamlField& type) const {
  const std::string wanted = type.string();
  std::vector<std::string> known;
  for (const auto& e : entries) {
    if (e.first == wanted) return e.second;
    known.push_back(e.first);
  }
  std::string reason = "unknown ";
  reason.append(kind).append(" type '").append(wanted).append("'");
  if (const auto hint = closest_match(wanted, known))
    reason.append("; did you mean '").append(*hint).append("'?");
  reason.append(" (known ").append(kind).append(" types: ").append(quoted_list(known)).append(")");
  type.fail(reason);
}

void ComponentRegistry::add_body(std::string type, BodyBuilder builder) {
  bodies_.add(std::move(type), std::move(builder));
}
void ComponentRegistry::add_joint(std::string type, JointBuilder builder) {
  joints_.add(std::move(type), std::move(builder));
}
void ComponentRegistry::add_effect(std::string type, EffectBuilder builder) {
  effects_.add(std::move(type), std::move(builder));
}
void ComponentRegistry::add_surface(std::string type, SurfaceBuilder builder) {
  surfaces_.add(std::move(type), std::move(builder));
}

BuiltBody ComponentRegistry::build_body(YamlMap& node, const std::string& name,
                                        const BuildContext& ctx) const {
  const BodyBuilder& builder = bodies_.find(node.required("type"));
  BuiltBody out = located(node.field(), [&] { return builder(node, name, ctx); });
  node.finish();
  const auto n = static_cast<std::size_t>(out.body ? out.body->coordinate_count() : -1);
  if (!out.body || out.position.size() != static_cast<Index>(n) ||
      out.velocity.size() != static_cast<Index>(n) || out.position_free.size() != n ||
      out.velocity_free.size() != n)
    throw std::logic_error("body builder for '" + name + "' returned inconsistent sizes");
  return out;
}

std::unique_ptr<Constraint> ComponentRegistry::build_joint(YamlMap& node, const std::string& name,
                                                           const BuildContext& ctx) const {
  const JointBuilder& builder = joints_.find(node.required("type"));
  auto out = located(node.field(), [&] { return builder(node, name, ctx); });
  node.finish();
  return out;
}

BuiltEffect ComponentRegistry::build_effect(YamlMap& node, const std::string& name,
                                            const BuildContext& ctx) const {
  const EffectBuilder& builder = effects_.find(node.required("type"));
  auto out = located(node.field(), [&] { return builder(node, name, ctx); });
  node.finish();
  return out;
}

void ComponentRegistry::add_effect_group(std::string type, EffectGroupBuilder builder) {
  effect_groups_.add(std::move(type), std::move(builder));
}

std::vector<BuiltEffect> ComponentRegistry::build_effects(YamlMap& node, const std::string& name,
                                                          const BuildContext& ctx) const {
  const YamlField type = node.required("type");
  const std::string wanted = type.string();
  for (const auto& e : effect_groups_.entries)
    if (e.first == wanted) {
      auto out = located(node.field(), [&] { return e.second(node, name, ctx); });
      node.finish();
      return out;
    }
  std::vector<BuiltEffect> out;
  out.push_back(build_effect(node, name, ctx));
  return out;
}

std::shared_ptr<const Surface> ComponentRegistry::build_surface(const YamlField& node,
                                                                const BuildContext& ctx) const {
  YamlMap map = node.map();
  const SurfaceBuilder& builder = surfaces_.find(map.required("type"));
  auto out = located(node, [&] { return builder(map, ctx); });
  map.finish();
  return out;
}

ComponentRegistry ComponentRegistry::builtin() {
  ComponentRegistry r;
  r.add_body("particle", build_particle);
  r.add_joint("point_on_surface", build_point_on_surface);
  r.add_surface("paraboloid", build_paraboloid);
  r.add_effect("gravity", build_gravity);
  register_effect_components(r);
  register_rigid_components(r);
  return r;
}

}  // namespace hamilton
