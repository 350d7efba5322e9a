#include "effect_yaml.hpp"

#include <sstream>
#include <string>
#include <vector>

#include "hamilton/body.hpp"
#include "joints/frame_yaml.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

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

Ends read_attachments(YamlMap& node, const BuildContext& ctx) {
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
  return {ends, bodies};
}

JointTarget read_joint_target(YamlMap& node, const BuildContext& ctx) {
  const YamlField field = node.required("joint");
  const Constraint& joint = ctx.bodies.joint(field);
  const int i = read_joint_coordinate(node, "coordinate", joint, field);
  return {joint, i, field};
}

}  // namespace hamilton
