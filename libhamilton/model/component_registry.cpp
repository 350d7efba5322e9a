#include "component_registry.hpp"

#include <stdexcept>

#include "hamilton/errors.hpp"

namespace hamilton {

const char* kind_name(ComponentKind kind) {
  switch (kind) {
    case ComponentKind::Body: return "body";
    case ComponentKind::Joint: return "joint";
    case ComponentKind::Effect: return "effect";
    case ComponentKind::Surface: return "surface";
  }
  return "component";
}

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

void ComponentRegistry::add(ComponentKind kind, std::string name, ComponentType type) {
  const std::string what = std::string(kind_name(kind)) + " type '" + name + "'";
  if (find(kind, name)) throw std::logic_error("ComponentRegistry: " + what + " registered twice");
  const bool has_builder = kind == ComponentKind::Body     ? bool(type.build_body)
                           : kind == ComponentKind::Joint  ? bool(type.build_joint)
                           : kind == ComponentKind::Effect ? bool(type.build_effect)
                                                           : bool(type.build_surface);
  if (!has_builder) throw std::logic_error("ComponentRegistry: " + what + " has no builder");
  type.kind = kind;
  type.name = std::move(name);
  types_.push_back(std::move(type));
}

const ComponentType* ComponentRegistry::find(ComponentKind kind, const std::string& name) const {
  for (const ComponentType& t : types_)
    if (t.kind == kind && t.name == name) return &t;
  return nullptr;
}

const ComponentType* ComponentRegistry::urdf_joint(const std::string& urdf_type) const {
  for (const ComponentType& t : types_)
    if (t.kind == ComponentKind::Joint && t.urdf)
      for (const std::string& u : t.urdf->urdf_types)
        if (u == urdf_type) return &t;
  return nullptr;
}

const ComponentType* ComponentRegistry::urdf_mimic() const {
  for (const ComponentType& t : types_)
    if (t.kind == ComponentKind::Joint && t.urdf_mimic) return &t;
  return nullptr;
}

const ComponentType* ComponentRegistry::urdf_damping() const {
  for (const ComponentType& t : types_)
    if (t.kind == ComponentKind::Effect && t.urdf_damping) return &t;
  return nullptr;
}

const ComponentType* ComponentRegistry::coordinate_limits() const {
  for (const ComponentType& t : types_)
    if (t.kind == ComponentKind::Joint && t.coordinate_limits) return &t;
  return nullptr;
}

const ComponentType& ComponentRegistry::find(ComponentKind kind, const YamlField& type) const {
  const std::string wanted = type.string();
  if (const ComponentType* t = find(kind, wanted)) return *t;
  std::vector<std::string> known;
  for (const ComponentType& t : types_)
    if (t.kind == kind) known.push_back(t.name);
  const char* what = kind_name(kind);
  std::string reason = "unknown ";
  reason.append(what).append(" type '").append(wanted).append("'");
  if (const auto hint = closest_match(wanted, known))
    reason.append("; did you mean '").append(*hint).append("'?");
  reason.append(" (known ").append(what).append(" types: ").append(quoted_list(known)).append(")");
  type.fail(reason);
}

BuiltBody ComponentRegistry::build_body(YamlMap& node, const std::string& name,
                                        const BuildContext& ctx) const {
  const ComponentType& type = find(ComponentKind::Body, node.required("type"));
  BuiltBody out = located(node.field(), [&] { return type.build_body(node, name, ctx); });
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
  const ComponentType& type = find(ComponentKind::Joint, node.required("type"));
  auto out = located(node.field(), [&] { return type.build_joint(node, name, ctx); });
  node.finish();
  return out;
}

std::vector<BuiltEffect> ComponentRegistry::build_effects(YamlMap& node, const std::string& name,
                                                          const BuildContext& ctx) const {
  const ComponentType& type = find(ComponentKind::Effect, node.required("type"));
  auto out = located(node.field(), [&] { return type.build_effect(node, name, ctx); });
  node.finish();
  return out;
}

std::shared_ptr<const Surface> ComponentRegistry::build_surface(const YamlField& node,
                                                                const BuildContext& ctx) const {
  YamlMap map = node.map();
  const ComponentType& type = find(ComponentKind::Surface, map.required("type"));
  auto out = located(node, [&] { return type.build_surface(map, ctx); });
  map.finish();
  return out;
}

}  // namespace hamilton
