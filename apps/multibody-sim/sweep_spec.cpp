#include "sweep_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace msim {

namespace {

// splitmix64: a fixed, well-mixed 64-bit hash, so that sample k's values
// need no generator state (any rank computes any run) and are the same on
// every platform (std's distributions are not).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) with 53 random bits.
double unit(std::uint64_t seed, long sample, std::size_t parameter) {
  const std::uint64_t h =
      mix(mix(seed) ^ mix(static_cast<std::uint64_t>(sample) * 0x100000001b3ULL + parameter));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

SweepValue value_of(const hamilton::YamlField& f) {
  const YAML::Node& n = f.node();
  if (n.IsScalar())
    return {n.Scalar(), n.Tag() == "!" ? SweepValue::Kind::Quoted : SweepValue::Kind::Plain};
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return {e.c_str(), SweepValue::Kind::Structured};
}

SweepParameter parameter(const hamilton::YamlField& f) {
  try {
    return {ModelPath(f.string()), f.location()};
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
}

void read_range(const hamilton::YamlField& f, SweepAxis& axis) {
  hamilton::YamlMap m = f.map();
  const double from = m.required("from").number();
  const double to = m.required("to").number();
  const hamilton::YamlField count_field = m.required("count");
  const int count = count_field.positive_integer();
  bool log = false;
  if (auto s = m.optional("spacing")) log = s->choice({"linear", "log"}) == "log";
  m.finish();
  if (log && !(from * to > 0.0))
    f.fail("a log range needs 'from' and 'to' of the same sign and not 0");
  for (int k = 0; k < count; ++k) {
    const double s = count == 1 ? 0.0 : double(k) / double(count - 1);
    double x = log ? from * std::pow(to / from, s) : from + (to - from) * s;
    // 15 significant digits: 0.005, not the 0.004999999999999999 of pow's rounding.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", x);
    x = std::strtod(buf, nullptr);
    if (k == count - 1) x = count == 1 ? from : to;  // the ends exactly as written
    axis.values.push_back(number_value(x));
    axis.value_where.push_back(f.location());
  }
}

SweepAxis read_axis(const hamilton::YamlField& f) {
  hamilton::YamlMap m = f.map();
  SweepAxis axis;
  if (auto samples = m.optional("samples")) {
    axis.samples = samples->positive_integer();
    if (auto seed = m.optional("seed")) {
      const double s = seed->number();
      if (!(s >= 0 && s == std::floor(s) && s < 9.0e15)) seed->fail("must be a whole number >= 0");
      axis.seed = static_cast<std::uint64_t>(s);
    }
    for (const hamilton::YamlField& entry : m.required("random").list(1)) {
      hamilton::YamlMap e = entry.map();
      axis.parameters.push_back(parameter(e.required("path")));
      const auto uniform = e.optional("uniform");
      const auto log_uniform = e.optional("log_uniform");
      if (bool(uniform) == bool(log_uniform))
        entry.fail("give one of 'uniform: [low, high]' and 'log_uniform: [low, high]'");
      const hamilton::YamlField& bounds = uniform ? *uniform : *log_uniform;
      const std::vector<hamilton::YamlField> b = bounds.list();
      if (b.size() != 2) bounds.fail("expected [low, high], got " + bounds.describe());
      const double lo = b[0].number(), hi = b[1].number();
      if (!(lo < hi)) bounds.fail("low must be below high");
      if (log_uniform && !(lo > 0.0)) bounds.fail("a log-uniform interval must be above 0");
      axis.low.push_back(lo);
      axis.high.push_back(hi);
      axis.log.push_back(bool(log_uniform));
      e.finish();
    }
    m.finish();
    return axis;
  }
  axis.parameters.push_back(parameter(m.required("path")));
  const auto values = m.optional("values");
  const auto range = m.optional("range");
  if (bool(values) == bool(range))
    f.fail("give the values of '" + axis.parameters[0].path.text() +
           "' as 'values: [...]' or 'range: {from, to, count}' (or make this a random axis "
           "with 'samples', 'seed' and 'random')");
  if (values) {
    for (const hamilton::YamlField& v : values->list(1)) {
      axis.values.push_back(value_of(v));
      axis.value_where.push_back(v.location());
    }
  } else {
    read_range(*range, axis);
  }
  m.finish();
  return axis;
}

SweepQuantity read_quantity(const hamilton::YamlField& f) {
  using Q = SweepQuantity;
  hamilton::YamlMap m = f.map();
  Q q;
  q.where = f.location();
  auto component = [](const hamilton::YamlField& c) {
    const std::string v = c.choice({"x", "y", "z", "magnitude"});
    return v == "magnitude" ? 3 : v[0] - 'x';
  };
  std::string signal_name;
  if (auto j = m.optional("joint")) {
    q.target = j->string();
    const auto rate_field = m.optional("rate");
    const bool rate = rate_field && rate_field->boolean();
    q.signal = rate ? Q::Signal::JointRate : Q::Signal::JointCoordinate;
    if (auto c = m.optional("coordinate")) q.coordinate = c->string();
    signal_name = q.target + "." + (q.coordinate.empty() ? "coordinate" : q.coordinate) +
                  (rate ? "_dot" : "");
  } else if (auto b = m.optional("body")) {
    q.target = b->string();
    const auto pos = m.optional("position");
    const auto vel = m.optional("velocity");
    if (bool(pos) == bool(vel))
      f.fail("give one of 'position: x|y|z|magnitude' and 'velocity: x|y|z|magnitude'");
    q.signal = pos ? Q::Signal::BodyPosition : Q::Signal::BodyVelocity;
    q.component = component(pos ? *pos : *vel);
    signal_name = q.target + (pos ? ".position." : ".velocity.") + (pos ? *pos : *vel).string();
  } else if (auto r = m.optional("reaction")) {
    q.target = r->string();
    const auto force = m.optional("force");
    const auto torque = m.optional("torque");
    if (bool(force) == bool(torque))
      f.fail("give one of 'force: x|y|z|magnitude' and 'torque: x|y|z|magnitude' (N, N m)");
    q.signal = force ? Q::Signal::Force : Q::Signal::Torque;
    q.component = component(force ? *force : *torque);
    signal_name = q.target + (force ? ".force." : ".torque.") + (force ? *force : *torque).string();
  } else {
    f.fail("a recorded quantity names a 'joint', a 'body' or a 'reaction'");
  }
  int reductions = 0;
  std::string reduce_name = "end";
  if (auto at = m.optional("at")) {
    ++reductions;
    reduce_name = at->choice({"end", "max", "min", "max_abs"});
    q.reduce = reduce_name == "max"       ? Q::Reduce::Max
               : reduce_name == "min"     ? Q::Reduce::Min
               : reduce_name == "max_abs" ? Q::Reduce::MaxAbs
                                          : Q::Reduce::End;
  }
  for (const auto& [key, kind] : {std::pair{"first_time_above", Q::Reduce::FirstAbove},
                                  {"first_time_below", Q::Reduce::FirstBelow},
                                  {"first_time_abs_above", Q::Reduce::FirstAbsAbove}})
    if (auto t = m.optional(key)) {
      ++reductions;
      q.reduce = kind;
      q.threshold = t->number();
      reduce_name = "first_time";
    }
  if (reductions > 1)
    f.fail("give one of 'at', 'first_time_above', 'first_time_below', 'first_time_abs_above'");
  if (auto n = m.optional("name")) {
    q.name = n->string();
    if (q.name.find_first_of(",\"\n") != std::string::npos)
      n->fail("a column name may not contain ',', '\"' or a line break");
  } else {
    q.name = signal_name + "." + reduce_name;
  }
  m.finish();
  return q;
}

}  // namespace

std::string number_text(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

SweepValue number_value(double x) { return {number_text(x), SweepValue::Kind::Plain}; }

std::vector<SweepValue> SweepAxis::at(long i) const {
  if (samples == 0) return {values[static_cast<std::size_t>(i)]};
  std::vector<SweepValue> out;
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const double u = unit(seed, i, j);
    out.push_back(number_value(log[j] ? low[j] * std::exp(u * std::log(high[j] / low[j]))
                                      : low[j] + u * (high[j] - low[j])));
  }
  return out;
}

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> names = {
      "steps",        "end_time",     "energy_max",           "energy_rms",       "energy_final",
      "position_max", "velocity_max", "energy_projected_max", "seconds_per_step", "load_seconds",
      "run_seconds",  "balance_max"};
  return names;
}

long SweepSpec::run_count() const {
  long n = 1;
  for (const SweepAxis& a : axes) n *= a.size();
  return n;
}

std::vector<const SweepParameter*> SweepSpec::parameters() const {
  std::vector<const SweepParameter*> out;
  for (const SweepAxis& a : axes)
    for (const SweepParameter& p : a.parameters) out.push_back(&p);
  return out;
}

std::vector<SweepValue> SweepSpec::values(long id) const {
  // Mixed radix, the last axis fastest.
  std::vector<long> index(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {
    index[a] = id % axes[a].size();
    id /= axes[a].size();
  }
  std::vector<SweepValue> out;
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (SweepValue& v : axes[a].at(index[a])) out.push_back(std::move(v));
  return out;
}

SweepSpec read_sweep(const std::string& path) {
  SweepSpec spec;
  spec.file = path;
  const hamilton::YamlField root = hamilton::parse_yaml(hamilton::read_model_file(path), path);
  if (!root.is_map()) root.fail("a sweep file is a map with 'model', 'parameters' and 'record'");
  hamilton::YamlMap top = root.map();
  const hamilton::YamlField model = top.required("model");
  if (model.is_map()) {
    spec.inline_model = true;
    spec.model_source = path;
    spec.model_text = hamilton::read_model_file(path);
  } else {
    const std::filesystem::path given = model.string();
    spec.model_source =
        (given.is_absolute() ? given : std::filesystem::path(path).parent_path() / given)
            .lexically_normal()
            .string();
    const std::string ext = std::filesystem::path(spec.model_source).extension().string();
    if (ext != ".yaml" && ext != ".yml")
      model.fail(
          "a sweep edits a YAML model (.yaml, .yml); to sweep a URDF, 'include:' it from "
          "a YAML model");
    try {
      spec.model_text = hamilton::read_model_file(spec.model_source);
    } catch (const hamilton::ModelError& e) {
      model.fail(e.what());
    }
  }
  if (auto set = top.optional("set")) {
    hamilton::YamlMap s = set->map();
    for (auto& [key, value] : s.all()) {
      try {
        spec.fixed.push_back({SweepParameter{ModelPath(key), value.location()}, value_of(value)});
      } catch (const std::invalid_argument& e) {
        value.fail(e.what());
      }
    }
  }
  for (const hamilton::YamlField& a : top.required("parameters").list(1))
    spec.axes.push_back(read_axis(a));
  if (auto e = top.optional("energy_limit")) {
    spec.energy_limit = e->number();
    if (*spec.energy_limit < 0.0) e->fail("must be >= 0 (0: no limit)");
  }
  spec.summary = {"steps", "energy_max", "position_max", "velocity_max"};
  if (auto r = top.optional("record")) {
    hamilton::YamlMap rec = r->map();
    if (auto s = rec.optional("summary")) {
      spec.summary.clear();
      for (const hamilton::YamlField& c : s->list())
        spec.summary.push_back(c.choice(summary_columns()));
    }
    if (auto q = rec.optional("quantities"))
      for (const hamilton::YamlField& e : q->list()) spec.quantities.push_back(read_quantity(e));
    if (auto t = rec.optional("trajectories")) spec.trajectories = t->string();
    rec.finish();
  }
  top.finish();

  // One column per name: a repeated parameter would be set twice per run.
  std::vector<std::string> columns = {"run", "completed", "failure"};
  for (const SweepParameter* p : spec.parameters()) {
    if (std::find(columns.begin(), columns.end(), p->path.text()) != columns.end())
      p->where.fail("'" + p->path.text() + "' is given twice (or clashes with a column name)");
    columns.push_back(p->path.text());
  }
  for (const auto& [p, v] : spec.fixed)
    if (std::find(columns.begin(), columns.end(), p.path.text()) != columns.end())
      p.where.fail("'" + p.path.text() + "' is swept by 'parameters': it cannot also be 'set'");
  for (const std::string& c : spec.summary) {
    if (std::find(columns.begin(), columns.end(), c) != columns.end())
      top.field().fail("record.summary names '" + c + "' twice");
    columns.push_back(c);
  }
  for (const SweepQuantity& q : spec.quantities) {
    if (std::find(columns.begin(), columns.end(), q.name) != columns.end())
      q.where.fail("the column '" + q.name + "' is there already: give the quantity a 'name'");
    columns.push_back(q.name);
  }
  double runs = 1.0;  // in floating point: a product that would overflow a long is caught
  for (const SweepAxis& a : spec.axes) runs *= double(a.size());
  if (runs > double(1L << 40))
    top.field().fail("the sweep has " + number_text(runs) + " runs, more than 2^40");
  return spec;
}

}  // namespace msim
