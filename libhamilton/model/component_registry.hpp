#pragma once
// Every component type a model file can name by `type:` (bodies, joints,
// effects, surfaces), each a ComponentType descriptor defined in the
// component's own source file (component_type.hpp). The YAML loader, the
// URDF loader, `multibody-sim types` and the conformance suite all iterate
// this one registry.
//
// Builders read their fields through YamlMap (so every field they do not
// ask for is reported as unknown) and fail with the field's location. A
// ModelError thrown by a component's constructor is turned into a
// ModelFileError at the component's node.
//
// Includes yaml-cpp (through yaml_reader.hpp): see the note there.

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "component_type.hpp"
#include "hamilton/system.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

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

class ComponentRegistry {
 public:
  // The types libhamilton ships: every HAMILTON_COMPONENT_TYPE of bodies/,
  // joints/ and effects/.
  static ComponentRegistry builtin();

  // Registers `type` under `kind` and `name` (throws std::logic_error when the
  // name is taken for that kind, or the builder of the kind is missing).
  void add(ComponentKind kind, std::string name, ComponentType type);

  // Every registered type, in registration order (kinds in the order body,
  // joint, effect, surface when built by builtin()).
  const std::vector<ComponentType>& types() const { return types_; }
  // The type `name` of `kind`, or nullptr.
  const ComponentType* find(ComponentKind kind, const std::string& name) const;
  // The joint type URDF's <joint type="urdf_type"> maps to, or nullptr.
  const ComponentType* urdf_joint(const std::string& urdf_type) const;
  // The types that build URDF's <mimic> and <dynamics damping>, or nullptr.
  const ComponentType* urdf_mimic() const;
  const ComponentType* urdf_damping() const;
  /// The joint type that builds a joint's `limits:` / <limit>, or nullptr.
  const ComponentType* coordinate_limits() const;

  // Each reads `type:` from `node`, runs its builder and then rejects the
  // keys the builder did not read.
  BuiltBody build_body(YamlMap& node, const std::string& name, const BuildContext& ctx) const;
  std::unique_ptr<Constraint> build_joint(YamlMap& node, const std::string& name,
                                          const BuildContext& ctx) const;
  // Every component one effect entry declares.
  std::vector<BuiltEffect> build_effects(YamlMap& node, const std::string& name,
                                         const BuildContext& ctx) const;
  // `node` is a map with its own `type:` (e.g. a joint's `surface:`).
  std::shared_ptr<const Surface> build_surface(const YamlField& node,
                                               const BuildContext& ctx) const;

 private:
  // The type named at `type` among those of `kind`; otherwise an error there
  // listing them, with a did-you-mean.
  const ComponentType& find(ComponentKind kind, const YamlField& type) const;

  std::vector<ComponentType> types_;
};

}  // namespace hamilton
