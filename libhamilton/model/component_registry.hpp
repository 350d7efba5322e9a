#pragma once
// The `type:` of every body, joint, effect and surface in a model file, mapped
// to the function that builds it from its YAML node. The loader only walks
// the lists and calls these; supporting a new joint type means adding one
// builder and one add_joint() line in component_registry.cpp, nothing else.
//
// Builders read their fields through YamlMap (so every field they do not
// ask for is reported as unknown) and fail with the field's location. A
// ModelError thrown by a component's constructor is turned into a
// ModelFileError at the component's node.
//
// Includes yaml-cpp (through yaml_reader.hpp): see the note there.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "hamilton/system.hpp"
#include "joints/surface.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

class ComponentRegistry;

// A body with its initial values, in the body's own coordinates.
struct BuiltBody {
  std::unique_ptr<Body> body;
  Vector position;  // coordinate_count() entries; 0 where free
  Vector velocity;
  // Where the file said `free` (solved from the constraints), per coordinate.
  std::vector<std::optional<FieldLocation>> position_free;
  std::vector<std::optional<FieldLocation>> velocity_free;
};

// An effect is conservative (a potential) or not (a generalized force).
using BuiltEffect = std::variant<std::unique_ptr<Potential>, std::unique_ptr<Force>>;

// The bodies built so far, by name.
class BodyLookup {
 public:
  explicit BodyLookup(const System& system) : system_(system) {}
  // The body named by the string at `name`; an unknown name is an error there
  // that lists the known bodies.
  const Body& get(const YamlField& name) const;
  std::vector<const Body*> all() const;
  // Names that are not bodies, with the reason given when one is asked for
  // (links an included URDF merged into another body).
  void explain_missing(std::map<std::string, std::string> reasons) {
    missing_ = std::move(reasons);
  }
  // The joint named by the string at `name`, among the joints built so far
  // (those listed before the entry that asks; every joint for an effect); an
  // unknown name is an error there that lists them.
  const Constraint& joint(const YamlField& name) const;

 private:
  const System& system_;
  std::map<std::string, std::string> missing_;
  // Names of the bodies and joints added so far, extended on each lookup:
  // a model of n joints loads in O(n), not O(n^2).
  mutable std::unordered_map<std::string, const Body*> body_index_;
  mutable std::unordered_map<std::string, const Constraint*> joint_index_;
  mutable std::size_t bodies_indexed_ = 0, joints_indexed_ = 0;
};

// What every builder may use besides its own node.
struct BuildContext {
  const BodyLookup& bodies;
  const ComponentRegistry& registry;
};

using BodyBuilder =
    std::function<BuiltBody(YamlMap& node, const std::string& name, const BuildContext& ctx)>;
using JointBuilder = std::function<std::unique_ptr<Constraint>(
    YamlMap& node, const std::string& name, const BuildContext& ctx)>;
using EffectBuilder =
    std::function<BuiltEffect(YamlMap& node, const std::string& name, const BuildContext& ctx)>;
// An effect entry that builds several components (a spring with `damping`
// is a spring and a damper).
using EffectGroupBuilder = std::function<std::vector<BuiltEffect>(
    YamlMap& node, const std::string& name, const BuildContext& ctx)>;
using SurfaceBuilder =
    std::function<std::shared_ptr<const Surface>(YamlMap& node, const BuildContext& ctx)>;

class ComponentRegistry {
 public:
  // The types libhamilton ships: bodies particle, rigid_body; joints
  // point_on_surface and the frame joints (rigid_components.cpp); effects
  // gravity and effect_components.cpp's; surfaces paraboloid and the quadrics.
  static ComponentRegistry builtin();

  void add_body(std::string type, BodyBuilder builder);
  void add_joint(std::string type, JointBuilder builder);
  void add_effect(std::string type, EffectBuilder builder);
  void add_surface(std::string type, SurfaceBuilder builder);
  // A group builder for `type` takes precedence over its single builder in
  // build_effects(); register both so build_effect() still knows the type.
  void add_effect_group(std::string type, EffectGroupBuilder builder);

  // Each reads `type:` from `node`, runs its builder and then rejects the
  // keys the builder did not read.
  BuiltBody build_body(YamlMap& node, const std::string& name, const BuildContext& ctx) const;
  std::unique_ptr<Constraint> build_joint(YamlMap& node, const std::string& name,
                                          const BuildContext& ctx) const;
  BuiltEffect build_effect(YamlMap& node, const std::string& name, const BuildContext& ctx) const;
  // Every component one effect entry declares: its group builder's, or its
  // single builder's one.
  std::vector<BuiltEffect> build_effects(YamlMap& node, const std::string& name,
                                         const BuildContext& ctx) const;
  // `node` is a map with its own `type:` (e.g. a joint's `surface:`).
  std::shared_ptr<const Surface> build_surface(const YamlField& node,
                                               const BuildContext& ctx) const;

 private:
  template <class Builder>
  struct Table {
    const char* kind;  // "body", "joint", ... for messages
    std::vector<std::pair<std::string, Builder>> entries;
    void add(std::string type, Builder builder);
    const Builder& find(const YamlField& type) const;
  };
  Table<BodyBuilder> bodies_{"body", {}};
  Table<JointBuilder> joints_{"joint", {}};
  Table<EffectBuilder> effects_{"effect", {}};
  Table<SurfaceBuilder> surfaces_{"surface", {}};
  Table<EffectGroupBuilder> effect_groups_{"effect", {}};
};

}  // namespace hamilton
