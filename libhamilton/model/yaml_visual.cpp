#include "yaml_visual.hpp"

#include "field_readers.hpp"
#include "mesh_path.hpp"

namespace hamilton {

namespace {

// `colour: [r, g, b]` or `[r, g, b, a]`, each in [0, 1].
Colour read_colour(const YamlField& field) {
  const std::vector<YamlField> entries = field.list();
  if (entries.size() != 3 && entries.size() != 4)
    field.fail("expected [r, g, b] or [r, g, b, a], each in [0, 1], got " + field.describe());
  double c[4] = {0.0, 0.0, 0.0, 1.0};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    c[i] = entries[i].number();
    if (c[i] < 0.0 || c[i] > 1.0)
      entries[i].fail("a colour component must be in [0, 1], got " + entries[i].describe());
  }
  return {c[0], c[1], c[2], c[3]};
}

// `scale: s` or `[sx, sy, sz]`.
Vector3 read_scale(const YamlField& field) {
  Vector3 s = field.is_list() ? field.vector3() : Vector3::Constant(field.number());
  if (!(s.minCoeff() > 0.0)) field.fail("a mesh scale must be positive, got " + field.describe());
  return s;
}

Visual read_visual(const YamlField& entry, const std::string& model_source) {
  YamlMap m = entry.map();
  Visual v;
  v.origin = model_source + ":" + std::to_string(entry.location().line);
  const std::string type =
      m.required("type").choice({"box", "sphere", "cylinder", "capsule", "mesh"});
  if (type == "box") {
    v.shape = Visual::Shape::Box;
    const YamlField size = m.required("size");
    v.size = size.vector3();  // m, full edge lengths
    if (!(v.size.minCoeff() > 0.0)) size.fail("a box's edges must be positive");
  } else if (type == "sphere") {
    v.shape = Visual::Shape::Sphere;
    v.size.x() = m.required("radius").positive_number();  // m
  } else if (type == "cylinder" || type == "capsule") {
    v.shape = type == "cylinder" ? Visual::Shape::Cylinder : Visual::Shape::Capsule;
    v.size.x() = m.required("radius").positive_number();  // m
    v.size.y() = m.required("length").positive_number();  // m, along the visual's z
  } else {
    v.shape = Visual::Shape::Mesh;
    const YamlField file = m.required("file");
    v.size = Vector3::Ones();
    if (auto f = m.optional("scale")) v.size = read_scale(*f);
    v.mesh_name = file.string();
    v.mesh_file = resolve_mesh_path(v.mesh_name, model_source);
  }
  if (auto f = m.optional("position")) v.p_BV = f->vector3();  // m, body frame
  v.R_BV = read_frame_orientation(m);  // `orientation:` or `axis:` (z), as every frame
  if (auto f = m.optional("colour")) v.colour = read_colour(*f);
  m.finish();
  return v;
}

}  // namespace

std::vector<Visual> read_visuals(const YamlField& field, const std::string& model_source) {
  std::vector<Visual> out;
  for (const YamlField& entry : field.list()) out.push_back(read_visual(entry, model_source));
  return out;
}

}  // namespace hamilton
