#include "yaml_loader.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include "component_registry.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/simulator.hpp"
#include "joints/joint_coordinates.hpp"
#include "utf8.hpp"
#include "yaml_include.hpp"
#include "yaml_joint_targets.hpp"
#include "yaml_reader.hpp"
#include "yaml_visual.hpp"

namespace hamilton {

namespace {

using FreeMarks = std::vector<std::optional<FieldLocation>>;

// Names label output columns ("particle.x") and failure reports, and must be
// unique across bodies, joints and effects (System::finalize).
// A string that will be printed and written to CSV headers: UTF-8.
std::string utf8_string(const YamlField& field) {
  std::string text = field.string();
  if (const std::size_t bad = invalid_utf8_offset(text); bad != std::string::npos) {
    std::ostringstream s;
    s << "not valid UTF-8: byte " << bad << " (0x" << std::hex
      << int(static_cast<unsigned char>(text[bad])) << ") of the name";
    field.fail(s.str());
  }
  return text;
}

std::string component_name(const YamlField& field) {
  std::string name = utf8_string(field);
  for (const char c : name) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '.' || c == '"')
      field.fail("'" + name +
                 "' cannot be a name: names label output columns (NAME.x), so they may not "
                 "contain spaces, ',', '.' or '\"'");
  }
  return name;
}

class NameTable {
 public:
  // `owner` is the component's path ("bodies[0]"); `where` is reported on a clash.
  void claim(const std::string& name, const std::string& owner, const YamlField& where,
             bool defaulted) {
    const auto [it, added] = uses_.try_emplace(name, Use{owner, where.location().line});
    if (added) return;
    std::ostringstream s;
    s << "duplicate name '" << name << "' (already used by " << it->second.owner;
    if (it->second.line > 0) s << " at line " << it->second.line;
    s << ")";
    if (defaulted) s << "; an effect without a name is named after its type, so give it a name";
    where.fail(s.str());
  }
  // A name taken by something outside this file (an included robot's link).
  void reserve(const std::string& name, const std::string& owner) {
    uses_.try_emplace(name, Use{owner, 0});
  }

 private:
  struct Use {
    std::string owner;
    int line;
  };
  std::unordered_map<std::string, Use> uses_;  // by name: O(1) per claim, loading stays linear
};

// The most bodies, joints or effects a model file may list (each), so that
// loading stays under 1 GB: a rigid body with its joint takes about 80 kB
// while the model is loaded and made consistent (docs/model-format.md).
constexpr std::size_t kMaxComponents = 10'000;

// A joint's `limits: [lower, upper]`: stops on its only coordinate, built by
// the registered type that declares them (ComponentType::coordinate_limits).
void add_joint_limits(System& system, const Constraint& joint, const YamlField& limits,
                      const std::optional<YamlField>& restitution,
                      const ComponentRegistry& registry) {
  const std::vector<YamlField> range = limits.list(2);
  if (range.size() != 2)
    limits.fail("limits is [lower, upper] (rad for angles, m for displacements)");
  const JointCoordinates* jc = joint_coordinates_of(joint);
  if (!jc || jc->joint_coordinate_count() != 1)
    limits.fail(
        "limits: [lower, upper] applies to a joint with one coordinate (revolute, "
        "prismatic, ...); for joint '" +
        joint.name() + "' add a joint_limit entry naming the coordinate");
  const double e = restitution ? restitution->number() : 0.0;
  const ComponentType* type = registry.coordinate_limits();
  if (!type) limits.fail("limits are not supported: no joint type builds them");
  try {
    system.add_constraint(type->coordinate_limits->make(coordinate_limits_name(joint.name()), joint,
                                                        range[0].number(), range[1].number(), e));
  } catch (const ModelError& err) {
    limits.fail(err.what());
  }
}

// The entries of `bodies:`, `joints:` or `effects:`, refused beyond the limit.
std::vector<YamlField> component_list(const YamlField& list, std::size_t min_size) {
  if (list.is_list() && list.node().size() > kMaxComponents) {
    std::ostringstream s;
    s << "lists " << list.node().size() << " entries, more than the " << kMaxComponents
      << " a model file may have";
    list.fail(s.str());
  }
  return list.list(min_size);
}

// The `simulation:` block. `policy_at` receives where initial_conditions was set.
SimulationSettings read_simulation(const YamlField& field,
                                   std::optional<FieldLocation>& policy_at) {
  SimulationSettings s;
  YamlMap m = field.map();
  if (auto f = m.optional("scheme"))
    s.scheme = f->choice({"endpoint", "midpoint", "implicit", "cvode", "ida"});
  const auto dt = m.optional("dt");
  if (dt) s.dt = dt->positive_number();
  const auto duration = m.optional("duration");
  if (duration) s.duration = duration->positive_number();
  // The step count has to be formable (at least 1, not beyond kMaxSteps).
  located(dt ? *dt : duration ? *duration : field, [&] { step_count(s.dt, s.duration); });
  if (auto f = m.optional("energy_scale")) s.energy_scale = f->positive_number();
  if (auto f = m.optional("initial_conditions")) {
    s.initial_conditions = f->choice({"project", "refuse"}) == "refuse"
                               ? InconsistentPolicy::Refuse
                               : InconsistentPolicy::Project;
    policy_at = f->location();
  }
  if (auto f = m.optional("newton")) {
    YamlMap n = f->map();
    if (auto g = n.optional("max_iterations")) s.newton.max_iterations = g->positive_integer();
    if (auto g = n.optional("residual_tolerance"))
      s.newton.residual_tolerance = g->positive_number();
    if (auto g = n.optional("increment_tolerance"))
      s.newton.increment_tolerance = g->positive_number();
    if (auto g = n.optional("polish")) s.newton.polish = g->boolean();
    if (auto g = n.optional("reuse_jacobian")) s.newton.reuse_jacobian = g->boolean();
    if (auto g = n.optional("linear_solver")) {
      const std::string v = g->choice({"auto", "dense", "klu", "block"});
      s.newton.linear_solver = v == "dense"   ? LinearSolver::Dense
                               : v == "klu"   ? LinearSolver::Klu
                               : v == "block" ? LinearSolver::Block
                                              : LinearSolver::Auto;
    }
    if (auto g = n.optional("divergence_factor")) {
      s.newton.divergence_factor = g->number();
      if (!(s.newton.divergence_factor > 1.0))
        g->fail("must be greater than 1, got " + g->describe());
    }
    n.finish();
  }
  if (auto f = m.optional("cvode_method")) s.cvode_method = f->choice({"adams", "bdf"});
  if (auto f = m.optional("ida_form")) s.ida_form = f->choice({"index2", "ggl"});
  if (auto f = m.optional("rtol")) s.rtol = f->positive_number();
  if (auto f = m.optional("atol")) s.atol = f->positive_number();
  if (auto f = m.optional("order")) {
    s.order = f->positive_integer();
    if (*s.order != 2 && *s.order != 4 && *s.order != 6 && *s.order != 8)
      f->fail("must be 2, 4, 6 or 8, got " + f->describe());
  }
  if (auto f = m.optional("adaptive")) s.adaptive = f->boolean();
  if (auto f = m.optional("formulation"))
    s.formulation = f->choice({"augmented", "reduced", "auto"});
  if (auto f = m.optional("step_reduction")) {
    YamlMap r = f->map();
    s.step_reduction.enabled = true;  // a step_reduction block turns it on unless it says not
    if (auto g = r.optional("enabled")) s.step_reduction.enabled = g->boolean();
    if (auto g = r.optional("max_halvings")) s.step_reduction.max_halvings = g->positive_integer();
    if (auto g = r.optional("grow_after")) s.step_reduction.grow_after = g->positive_integer();
    r.finish();
  }
  m.finish();
  return s;
}

// The Jacobian of the system's rows, then of the held rows that join the
// position (or velocity) projection: the rows make_consistent solves.
Matrix projection_jacobian(const System& system, const State& s, const std::vector<HeldRow>& held,
                           bool positions) {
  const int n = system.coordinate_count();
  int m = system.constraint_count();
  for (const HeldRow& h : held)
    if (h.in_projection(positions)) m += h.constraint->rows();
  Matrix G = Matrix::Zero(m, n);
  if (system.constraint_count() > 0)
    system.constraint_jacobian(s.q, s.t, G.topRows(system.constraint_count()));
  int row = system.constraint_count();
  for (const HeldRow& h : held) {
    if (!h.in_projection(positions)) continue;
    const Constraint& c = *h.constraint;
    Vector local(c.local_size());
    gather(c, s.q, local);
    Matrix Gl(c.rows(), c.local_size());
    c.jacobian(local, s.t, Gl);
    for (int j = 0; j < c.local_size(); ++j)
      G.block(row, c.dofs()[static_cast<std::size_t>(j)], c.rows(), 1) += Gl.col(j);
    row += c.rows();
  }
  return G;
}

// A `free` entry must be fixed by the constraints or the `initial:` targets
// held with them: its column of G has to be independent of the other free
// columns. Otherwise make_consistent would leave it at 0 without a word.
void check_free_determined(const System& system, const State& s, const FreeMarks& free,
                           const std::vector<HeldRow>& held, bool positions) {
  if (std::none_of(free.begin(), free.end(), [](const auto& mark) { return mark.has_value(); }))
    return;  // nothing to check, and no dense G for a large model
  const char* quantity = positions ? "position" : "velocity";
  const int n = system.coordinate_count();
  const Matrix G = projection_jacobian(system, s, held, positions);
  const Index m = G.rows();
  // All free columns at once first: independent (the usual case) means
  // done, in one factorization; only otherwise are they added one by one to
  // name the first dependent entry (a rank per entry is O(k^4) for k free
  // entries, seconds for a few hundred).
  Matrix all(m, 0);
  for (int i = 0; i < n; ++i)
    if (free[static_cast<std::size_t>(i)]) {
      all.conservativeResize(m, all.cols() + 1);
      all.col(all.cols() - 1) = G.col(i);
    }
  if (all.cols() == 0 || (m > 0 && Eigen::FullPivLU<Matrix>(all).rank() == all.cols())) return;
  Matrix columns(m, 0);
  Index rank = 0;
  const auto names = system.coordinate_names();
  std::vector<std::string> earlier;  // free entries already accounted for
  for (int i = 0; i < n; ++i) {
    const auto& mark = free[static_cast<std::size_t>(i)];
    if (!mark) continue;
    columns.conservativeResize(m, columns.cols() + 1);
    columns.col(columns.cols() - 1) = G.col(i);
    const Index r = m > 0 ? Eigen::FullPivLU<Matrix>(columns).rank() : 0;
    const std::string& name = names[static_cast<std::size_t>(i)];
    if (r <= rank) {
      std::string reason = "'free' ";
      reason.append(quantity).append(" of ").append(name).append(
          " is not determined by the constraints");
      if (earlier.empty()) {
        reason.append("; give a number");
      } else {
        reason.append(" together with the 'free' ");
        for (std::size_t k = 0; k < earlier.size(); ++k)
          reason.append(k > 0 ? ", " : "").append(earlier[k]);
        reason.append("; give a number for one of them");
      }
      mark->fail(reason);
    }
    earlier.push_back(name);
    rank = r;
  }
}

std::vector<bool> free_mask(const FreeMarks& marks) {
  std::vector<bool> out(marks.size());
  for (std::size_t i = 0; i < marks.size(); ++i) out[i] = marks[i].has_value();
  return out;
}

Model build_model(const YamlField& root, const std::string& source,
                  const ComponentRegistry& registry) {
  if (root.is_null()) root.fail("the model is empty: expected a map with at least 'bodies'");
  YamlMap top = root.map();
  Model model;
  model.source = source;
  if (auto f = top.optional("name"))
    model.name = utf8_string(*f);
  else
    model.name = std::filesystem::path(source).stem().string();
  if (auto f = top.optional("description")) model.description = f->string();

  NameTable names;
  BodyLookup lookup(model.system);
  const BuildContext ctx{lookup, registry};

  // Bodies, with their initial values concatenated in System order: an
  // included robot's first.
  std::vector<double> q0, v0;
  FreeMarks q_free, v_free;
  std::optional<IncludedRobot> included;
  const auto include = top.optional("include");
  if (include) {
    included = include_urdf(*include, source, model.system);
    const UrdfRobot& robot = included->robot;
    for (const std::string& n : robot.names)
      names.reserve(n, "the included robot " + included->file);
    lookup.explain_missing(merged_link_notes(*included));
    model.geometry = robot.geometry;
    q0.assign(robot.q0.data(), robot.q0.data() + robot.q0.size());
    v0.assign(robot.v0.data(), robot.v0.data() + robot.v0.size());
    q_free.resize(q0.size());
    v_free.resize(v0.size());
  }
  // With an include, the file's own bodies are additions and may be none.
  const auto bodies_field = include ? top.optional("bodies") : top.required("bodies");
  const YamlField bodies = bodies_field ? *bodies_field : *include;
  for (const YamlField& entry :
       bodies_field ? component_list(bodies, include ? 0 : 1) : std::vector<YamlField>{}) {
    YamlMap node = entry.map();
    const YamlField name_field = node.required("name");
    const std::string name = component_name(name_field);
    names.claim(name, entry.path(), name_field, false);
    if (auto f = node.optional("visual")) model.geometry.visuals[name] = read_visuals(*f, source);
    BuiltBody b = registry.build_body(node, name, ctx);
    for (Index i = 0; i < b.position.size(); ++i) {
      q0.push_back(b.position[i]);
      v0.push_back(b.velocity[i]);
    }
    q_free.insert(q_free.end(), b.position_free.begin(), b.position_free.end());
    v_free.insert(v_free.end(), b.velocity_free.begin(), b.velocity_free.end());
    model.system.add_body(std::move(b.body));
  }

  const auto joints = top.optional("joints");
  if (joints) {
    for (const YamlField& entry : component_list(*joints, 0)) {
      YamlMap node = entry.map();
      const YamlField name_field = node.required("name");
      const std::string name = component_name(name_field);
      names.claim(name, entry.path(), name_field, false);
      // `limits: [lower, upper]` (rad or m) and `limit_restitution`: stops on
      // the joint's coordinate, a joint_limit of their own (joints/joint_limit.hpp).
      const auto limits = node.optional("limits");
      const auto limit_e = node.optional("limit_restitution");
      const Constraint& joint = model.system.add_constraint(registry.build_joint(node, name, ctx));
      if (limits)
        add_joint_limits(model.system, joint, *limits, limit_e, registry);
      else if (limit_e)
        limit_e->fail("limit_restitution without limits");
    }
  }

  if (auto effects = top.optional("effects")) {
    for (const YamlField& entry : component_list(*effects, 0)) {
      YamlMap node = entry.map();
      const YamlField type_field = node.required("type");
      const auto name_field = node.optional("name");
      const std::string name = component_name(name_field ? *name_field : type_field);
      names.claim(name, entry.path(), name_field ? *name_field : type_field, !name_field);
      for (BuiltEffect& effect : registry.build_effects(node, name, ctx))
        std::visit(
            [&](auto&& e) {
              using T = std::decay_t<decltype(e)>;
              if constexpr (std::is_same_v<T, std::unique_ptr<Potential>>)
                model.system.add_potential(std::move(e));
              else
                model.system.add_force(std::move(e));
            },
            effect);
    }
  }

  std::optional<FieldLocation> policy_at;
  if (auto f = top.optional("simulation")) model.simulation = read_simulation(*f, policy_at);
  const auto initial = top.optional("initial");
  top.finish();

  located(root, [&] { model.system.finalize(); });
  const std::vector<HeldRow> held =
      initial ? read_initial_joint_targets(*initial, model.system, 0.0) : std::vector<HeldRow>{};

  InitialState& init = model.initial;
  init.state.t = 0.0;
  init.state.q = Eigen::Map<const Vector>(q0.data(), static_cast<Index>(q0.size()));
  init.state.v = Eigen::Map<const Vector>(v0.data(), static_cast<Index>(v0.size()));
  init.position_free = free_mask(q_free);
  init.velocity_free = free_mask(v_free);

  // Unsatisfiable constraints are the joints' fault more often than the
  // bodies', or that of the joint coordinates asked for.
  located(!held.empty() ? *initial
          : joints      ? *joints
                        : bodies,
          [&] {
            model.consistency =
                make_consistent(model.system, init, InconsistentPolicy::Project, 1e-13, held);
          });
  check_free_determined(model.system, init.state, q_free, held, true);
  check_free_determined(model.system, init.state, v_free, held, false);

  if (included && included->options.gravity && model.simulation.energy_scale <= 0.0)
    model.simulation.energy_scale = gravity_energy_scale(
        model.system, init.state, included->options.g, included->robot.root_origin);

  const ConsistencyReport& r = model.consistency;
  if (!held.empty()) {
    // Given joint coordinates make the bodies' poses a starting guess only.
    logger()->info(
        "{}: bodies placed at the joint coordinates of 'initial': moved by up to {:.3g} m, "
        "velocities by up to {:.3g} m/s",
        source, r.position_moved, r.velocity_moved);
  } else if (r.moved_given_values()) {
    if (model.simulation.initial_conditions == InconsistentPolicy::Refuse) {
      std::ostringstream msg;
      msg << "the given initial conditions violate the constraints (they would move by "
          << r.position_moved << " m in position and " << r.velocity_moved
          << " m/s in velocity) and initial_conditions is 'refuse'";
      policy_at->fail(msg.str());
    }
    logger()->warn(
        "{}: initial conditions moved onto the constraints: positions by up to {:.3g} m, "
        "velocities by up to {:.3g} m/s{}",
        source, r.position_moved, r.velocity_moved, r.where_moved());
  }
  return model;
}

}  // namespace

Model load_yaml_model(const std::string& path) {
  return load_yaml_model_from_string(read_model_file(path), path);
}

Model load_yaml_model_from_string(const std::string& text, const std::string& display_name) {
  return load_yaml_model_from_string(text, display_name, ComponentRegistry::builtin());
}

Model load_yaml_model_from_string(const std::string& text, const std::string& display_name,
                                  const ComponentRegistry& registry) {
  return build_model(parse_yaml(text, display_name), display_name, registry);
}

Model load_yaml_model(const YamlField& root, const std::string& source) {
  return build_model(root, source, ComponentRegistry::builtin());
}

}  // namespace hamilton
