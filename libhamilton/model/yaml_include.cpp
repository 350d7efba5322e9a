#include "yaml_include.hpp"

#include <filesystem>
#include <system_error>

namespace hamilton {

namespace {

// `joint_positions: {shoulder_pan_joint: 0.5, ...}`, rad or m (rates: per s).
// Returns where each value was written, for errors about it.
std::map<std::string, YamlField> read_joint_values(const YamlField& field,
                                                   std::map<std::string, double>& values) {
  std::map<std::string, YamlField> where;
  YamlMap m = field.map();
  for (const auto& [joint, value] : m.all()) {
    values[joint] = value.number();
    where.emplace(joint, value);
  }
  return where;
}

std::string resolve(const YamlField& field, const std::string& model_source) {
  const std::filesystem::path given(field.string());
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(model_source).parent_path() / given;
  if (const auto why = not_a_regular_file(path.string()))
    field.fail("'" + path.string() + "' cannot be included: " + *why + ", not a URDF file");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    field.fail("no URDF file '" + path.string() + "'" +
               (given.is_absolute() ? std::string() : " (paths are relative to the model file)"));
  return path.string();
}

}  // namespace

IncludedRobot include_urdf(const YamlField& include, const std::string& model_source,
                           System& system) {
  YamlMap m = include.map();
  IncludedRobot out;
  const YamlField urdf_field = m.required("urdf");
  out.file = resolve(urdf_field, model_source);
  if (!out.file.ends_with(".urdf"))
    urdf_field.fail("an include is a URDF file (.urdf), got '" + urdf_field.string() + "'");
  UrdfOptions& o = out.options;
  if (auto f = m.optional("gravity")) {
    // true / false, or the acceleration itself (m/s^2).
    if (f->is_list()) {
      o.g = f->vector3();
    } else {
      o.gravity = f->boolean();
    }
  }
  if (auto f = m.optional("merge_fixed_joints")) o.merge_fixed_joints = f->boolean();
  if (auto f = m.optional("joint_damping")) o.joint_damping = f->boolean();
  if (auto f = m.optional("joint_limits")) o.joint_limits = f->boolean();
  std::map<std::string, YamlField> positions_at, velocities_at;
  if (auto f = m.optional("joint_positions"))
    positions_at = read_joint_values(*f, o.joint_positions);
  if (auto f = m.optional("joint_velocities"))
    velocities_at = read_joint_values(*f, o.joint_velocities);
  m.finish();

  const UrdfOptionError at_the_entry = [&](const std::string& option, const std::string& joint,
                                           const std::string& reason) {
    const auto& table = option == "joint_positions" ? positions_at : velocities_at;
    const auto it = table.find(joint);
    if (it != table.end()) it->second.fail(reason);
  };
  out.robot = add_urdf_robot(system, read_model_file(out.file), out.file, o, at_the_entry);
  return out;
}

std::map<std::string, std::string> merged_link_notes(const IncludedRobot& included) {
  std::map<std::string, std::string> out;
  for (const auto& [link, body] : included.robot.merged_links) {
    std::string why = "link '" + link + "' of " + included.file + " is not a body of its own: ";
    if (body == "world")
      why += "it is massless and fixed to the world, so it is part of the world; write 'world'";
    else
      why += "a fixed joint merged it into body '" + body + "'; write '" + body +
             "' (with include.merge_fixed_joints: false a link with mass stays a body)";
    out.emplace(link, why);
  }
  return out;
}

}  // namespace hamilton
