#pragma once
// The descriptor of one component type (a body, joint, effect or surface a
// model file can name by `type:`): everything the loaders, `multibody-sim
// types` and the conformance suite need to know about it, in one value that
// the component's own source file defines (bodies/, joints/, effects/):
//
//   HAMILTON_COMPONENT_TYPE(joint, revolute) {
//     ComponentType t;
//     t.summary = "...";
//     t.fields = {...};
//     t.build_joint = ...;
//     t.conformance = ConformanceFixture{...};
//     return t;
//   }
//
// The build collects every HAMILTON_COMPONENT_TYPE line of the component
// libraries' sources into one generated list (libhamilton/model/CMakeLists.txt),
// which ComponentRegistry::builtin() registers. That list is compiled into
// hamilton_model and names each descriptor function, so the linker keeps
// them from the static libraries. A piece a later step needs from every type
// (a reduced-coordinate parametrization, a unilateral part) is one more field
// here.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "hamilton/system.hpp"
#include "model/yaml_reader.hpp"

namespace hamilton {

class BodyLookup;
class ComponentRegistry;
class Surface;
struct FramePlacement;

enum class ComponentKind { Body, Joint, Effect, Surface };
const char* kind_name(ComponentKind kind);  // "body", "joint", "effect", "surface"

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

// What every builder may use besides its own node.
struct BuildContext {
  const BodyLookup& bodies;
  const ComponentRegistry& registry;
};

using BodyBuilder =
    std::function<BuiltBody(YamlMap& node, const std::string& name, const BuildContext& ctx)>;
using JointBuilder = std::function<std::unique_ptr<Constraint>(
    YamlMap& node, const std::string& name, const BuildContext& ctx)>;
// Every component one effect entry declares (a spring with `damping` is a
// spring and a damper).
using EffectBuilder = std::function<std::vector<BuiltEffect>(YamlMap& node, const std::string& name,
                                                             const BuildContext& ctx)>;
using SurfaceBuilder =
    std::function<std::shared_ptr<const Surface>(YamlMap& node, const BuildContext& ctx)>;

// One field of the YAML entry, for `multibody-sim types NAME` and the docs.
struct FieldSpec {
  std::string key;
  std::string unit;      // "m", "kg m^2", "rad", "" for none
  std::string fallback;  // the default as the user would write it; "" = required
  std::string meaning;   // one line
};

// A joint type URDF names: which <joint type=...> values map to it, and how
// it is built from the two frames the URDF joint places.
struct UrdfMapping {
  std::vector<std::string> urdf_types;  // "revolute", "continuous", ...
  std::function<std::unique_ptr<Constraint>(const std::string& name, const Body* A,
                                            const FramePlacement& X_AF, const Body* B,
                                            const FramePlacement& X_BM)>
      make;
};

// What URDF writes inside a <joint> element, on that joint's one coordinate,
// rather than as a joint of its own: <mimic joint multiplier offset> (a
// constraint) and <dynamics damping> (a force). The URDF loader builds each
// through the registered type that declares it.
struct UrdfMimic {
  std::function<std::unique_ptr<Constraint>(const std::string& name, const Constraint& follower,
                                            const Constraint& leader, double multiplier,
                                            double offset)>
      make;
};
struct UrdfDamping {
  std::function<std::unique_ptr<Force>(const std::string& name, const Constraint& joint,
                                       double damping)>
      make;  // damping in N m s/rad or N s/m
};

// Stops on a joint's only coordinate, which the loaders add where a joint
// asks for them (a YAML joint's `limits: [lower, upper]`, URDF's <limit
// lower upper>), built through the registered type that declares it. The
// limits of joint J are named "J.limits".
struct CoordinateLimits {
  std::function<std::unique_ptr<Constraint>(const std::string& name, const Constraint& joint,
                                            double lower, double upper, double restitution)>
      make;  // lower, upper in rad or m
};
inline std::string coordinate_limits_name(const std::string& joint) { return joint + ".limits"; }

// The conformance suite's input (tests/test_conformance.cpp). Each case is a
// small model file in which the component under test is named `tested` (a
// body type: the body; a surface type: a point_on_surface joint on it); the
// suite checks it at the case's initial configuration and at random
// perturbations of it.
struct ConformanceCase {
  std::string label;           // "rigid-rigid", "near the gimbal lock", ...
  std::string model;           // YAML text
  double perturbation = 0.3;   // scale of the random perturbations of q and v (0: none)
  int joint_coordinates = -1;  // >= 0: overrides the claim (a side without axes has fewer)
  int quadratic = -1;          // >= 0: overrides the claim (a sphere's gap where a point's is not)
};

// What the component claims; the suite checks each claim.
struct ConformanceClaims {
  bool quadratic = false;         // g (or V) quadratic in q: its discrete gradient is exact
  bool constant_hessian = false;  // d2g (or d2V) independent of q and t
  int joint_coordinates = 0;      // joint coordinates it reports (JointCoordinates)
  bool zero_hessian = false;      // a potential whose Hessian is zero (gravity)
  bool tree_piece = false;        // a joint that can be a tree edge of the reduced step (TreeJoint)
};

struct ConformanceFixture {
  ConformanceClaims claims;
  std::vector<ConformanceCase> cases;
};

struct ComponentType {
  ComponentKind kind = ComponentKind::Joint;
  std::string name;     // the `type:` value (set by the registry from the declaration)
  std::string summary;  // one line, for `multibody-sim types`
  std::vector<FieldSpec> fields;
  // The builder of its kind.
  BodyBuilder build_body;
  JointBuilder build_joint;
  EffectBuilder build_effect;
  SurfaceBuilder build_surface;
  std::optional<UrdfMapping> urdf;
  std::optional<UrdfMimic> urdf_mimic;                // a joint type: builds URDF's <mimic>
  std::optional<UrdfDamping> urdf_damping;            // an effect type: builds <dynamics damping>
  std::optional<CoordinateLimits> coordinate_limits;  // a joint type: `limits:` and <limit>
  std::optional<ConformanceFixture> conformance;
};

}  // namespace hamilton

// Declares the descriptor function of component type `type` of kind `kind`
// (body, joint, effect, surface); follow it by the function body. At the start
// of a line, so that the build finds it.
#define HAMILTON_COMPONENT_TYPE(kind, type) \
  ::hamilton::ComponentType hamilton_describe_##kind##_##type()
