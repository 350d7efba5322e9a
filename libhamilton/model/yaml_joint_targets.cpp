#include "yaml_joint_targets.hpp"

#include <map>
#include <sstream>

#include "effects/joint_targets.hpp"
#include "joints/joint_coordinates.hpp"

namespace hamilton {

namespace {

// The joints (not the bodies' own rows) that have joint coordinates.
std::vector<std::string> joints_with_coordinates(const System& system) {
  std::vector<std::string> out;
  const auto& cs = system.constraints();
  for (std::size_t c = system.internal_constraint_count(); c < cs.size(); ++c)
    if (const auto* jc = joint_coordinates_of(*cs[c]); jc && jc->joint_coordinate_count() > 0)
      out.push_back(cs[c]->name());
  return out;
}

const Constraint& joint_named(const System& system, const std::string& name,
                              const YamlField& where) {
  const auto& cs = system.constraints();
  for (std::size_t c = system.internal_constraint_count(); c < cs.size(); ++c)
    if (cs[c]->name() == name) return *cs[c];
  std::ostringstream s;
  const auto known = joints_with_coordinates(system);
  s << "no joint '" << name << "' in the model";
  if (auto close = closest_match(name, known)) s << "; did you mean '" << *close << "'?";
  s << " (joints with coordinates: " << (known.empty() ? "none" : quoted_list(known)) << ")";
  where.fail(s.str());
}

// The values of one entry: a number for a one-coordinate joint, else a list.
std::vector<double> entry_values(const Constraint& joint, const YamlField& value) {
  const JointCoordinates* jc = joint_coordinates_of(joint);
  const int count = jc ? jc->joint_coordinate_count() : 0;
  if (count == 0)
    value.fail("joint '" + joint.name() + "' (" + std::string(joint.type()) +
               ") has no joint coordinates to give");
  std::vector<double> out;
  if (value.is_list()) {
    for (const YamlField& v : value.list()) out.push_back(v.number());
  } else {
    out.push_back(value.number());
  }
  if (static_cast<int>(out.size()) != count) {
    std::ostringstream s;
    s << "joint '" << joint.name() << "' (" << joint.type() << ") has " << count
      << (count == 1 ? " coordinate" : " coordinates") << " (";
    for (int i = 0; i < count; ++i) s << (i ? ", " : "") << jc->joint_coordinate_name(i);
    s << "); got " << out.size() << (out.size() == 1 ? " value" : " values");
    value.fail(s.str());
  }
  return out;
}

}  // namespace

std::vector<HeldRow> read_initial_joint_targets(const YamlField& initial, const System& system,
                                                double t0) {
  YamlMap m = initial.map();
  // (joint, coordinate) -> target, and where it was first written.
  std::map<std::pair<const Constraint*, int>, std::pair<JointTarget, YamlField>> targets;
  std::vector<std::pair<const Constraint*, int>> order;
  auto read = [&](const char* key, bool positions) {
    const auto f = m.optional(key);
    if (!f) return;
    YamlMap values = f->map();
    for (const auto& [name, value] : values.all()) {
      const Constraint& joint = joint_named(system, name, value);
      const std::vector<double> v = entry_values(joint, value);
      for (int i = 0; i < static_cast<int>(v.size()); ++i) {
        const auto key_i = std::make_pair(&joint, i);
        auto it = targets.find(key_i);
        if (it == targets.end()) {
          it = targets.emplace(key_i, std::make_pair(JointTarget{&joint, i, {}, {}}, value)).first;
          order.push_back(key_i);
        }
        (positions ? it->second.first.position : it->second.first.rate) =
            v[static_cast<std::size_t>(i)];
      }
    }
  };
  read("joint_positions", true);
  read("joint_velocities", false);
  m.finish();
  std::vector<HeldRow> out;
  for (const auto& key : order) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one.
    const auto& entry = targets.at(key);
    const auto& target = entry.first;
    out.push_back(located(entry.second, [&] { return held_joint_target(target, t0); }));
  }
  return out;
}

}  // namespace hamilton
