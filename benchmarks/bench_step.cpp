// Per-step cost of the schemes on the models of models/ and on generated
// N-link chains (model/chain_model.hpp). One benchmark iteration is one
// step; a run restarts from the initial state at the model's duration.
// Counters: Newton iterations per step and, for the endpoint scheme,
// factorizations per step; the chain's breakdown (assembly, factorization,
// solve in us per step) comes from Newton's own timers (NewtonOptions::profile,
// off everywhere else so that the clock reads do not cost the other numbers).
// docs/performance.md reads these out; scripts/bench.sh runs them.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <climits>
#include <map>
#include <memory>
#include <string>

#include "hamilton/contact_scheme.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/chain_model.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "schemes/scheme_factory.hpp"

namespace {

using hamilton::HamiltonOptions;
using hamilton::HamiltonScheme;
using hamilton::Model;

// Models are loaded once per process: the 10000-link chain takes seconds to set up.
const Model& model_named(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& slot = cache[name];
  if (!slot) {
    if (name.rfind("chain", 0) == 0) {
      slot = std::make_unique<Model>(hamilton::make_chain_model(std::stoi(name.substr(5))));
    } else if (name.ends_with(".urdf")) {
      // The robots from their reference pose, which the Panda's joint 4
      // limits exclude: their step costs without the stops.
      hamilton::UrdfOptions o;
      o.joint_limits = false;
      slot = std::make_unique<Model>(
          hamilton::load_urdf_model(std::string(HAMILTON_MODELS_DIR) + "/" + name, o));
    } else {
      slot = std::make_unique<Model>(
          hamilton::load_model(std::string(HAMILTON_MODELS_DIR) + "/" + name));
    }
  }
  return *slot;
}

struct StepCount {
  long steps = 0, iterations = 0;
};

// The stepping loop of every benchmark here: `scheme` stepped once per
// benchmark iteration from the model's start, restarted at the end of the
// model's run (`before_restart` called first, to collect what the scheme
// counted); a failed step ends the benchmark with its reason.
template <class BeforeRestart>
StepCount step_loop(benchmark::State& st, const Model& model, hamilton::Scheme& scheme,
                    BeforeRestart before_restart) {
  scheme.initialize(model.initial.state);
  const double h = model.simulation.dt;
  const double t_end = model.simulation.duration;
  StepCount count;
  for (auto _ : st) {
    if (scheme.state().t + h > t_end) {
      before_restart();
      scheme.initialize(model.initial.state);
    }
    const hamilton::StepReport r = scheme.advance(h);
    if (!r.ok()) {
      st.SkipWithError(r.reason.c_str());
      break;
    }
    count.iterations += r.newton_iterations;
    ++count.steps;
  }
  return count;
}

// Steps the endpoint scheme with the given options; counts per step.
void step_endpoint(benchmark::State& st, const Model& model, HamiltonOptions options) {
  HamiltonScheme scheme(model.system, options);
  hamilton::NewtonProfile work;  // summed over restarts
  auto add = [&work](const hamilton::NewtonProfile& p) {
    work.factorizations += p.factorizations;
    work.jacobian_evaluations += p.jacobian_evaluations;
    work.assembly_seconds += p.assembly_seconds;
    work.factorization_seconds += p.factorization_seconds;
    work.solve_seconds += p.solve_seconds;
  };
  const StepCount c = step_loop(st, model, scheme, [&] { add(scheme.newton_profile()); });
  add(scheme.newton_profile());
  const double n = c.steps ? double(c.steps) : 1.0;
  st.counters["newton_per_step"] = double(c.iterations) / n;
  st.counters["factorizations_per_step"] = double(work.factorizations) / n;
  st.counters["unknowns"] = scheme.unknown_count();
  st.counters["dense"] = scheme.storage() == hamilton::Storage::Dense ? 1 : 0;
  st.counters["block"] = scheme.storage() == hamilton::Storage::Block ? 1 : 0;
  if (options.newton.profile) {
    st.counters["assembly_us"] = 1e6 * work.assembly_seconds / n;
    st.counters["factorization_us"] = 1e6 * work.factorization_seconds / n;
    st.counters["solve_us"] = 1e6 * work.solve_seconds / n;
    st.counters["assembly_us_per_evaluation"] =
        1e6 * work.assembly_seconds / double(std::max(1L, work.jacobian_evaluations));
  }
}

HamiltonOptions endpoint_options(bool reuse_jacobian) {
  HamiltonOptions o;
  o.newton.reuse_jacobian = reuse_jacobian;
  return o;
}

// --- the per-step goals: the endpoint scheme on every scene ----

const char* const kModels[] = {"bowl.yaml",       "S1_pendulum.yaml",    "S2_double_pendulum.yaml",
                               "S4_fourbar.yaml", "urdf/ur5_robot.urdf", "urdf/panda.urdf"};

// range(0): the model; range(1): 1 = modified Newton (reuse_jacobian).
void BM_Endpoint(benchmark::State& st) {
  const char* file = kModels[st.range(0)];
  st.SetLabel(std::string(file) + (st.range(1) ? " reuse" : " fresh"));
  step_endpoint(st, model_named(file), endpoint_options(st.range(1) != 0));
}
BENCHMARK(BM_Endpoint)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0, 1}});

// range(0): N links; range(1): modified Newton.
void BM_Chain(benchmark::State& st) {
  const int links = static_cast<int>(st.range(0));
  st.SetLabel(st.range(1) ? "reuse" : "fresh");
  step_endpoint(st, model_named("chain" + std::to_string(links)),
                endpoint_options(st.range(1) != 0));
}
BENCHMARK(BM_Chain)
    ->ArgsProduct({{1, 10, 100, 200, 1000, 10000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Where a chain's step goes: assembly, factorization, solves (Newton's timers).
void BM_ChainBreakdown(benchmark::State& st) {
  HamiltonOptions o = endpoint_options(st.range(1) != 0);
  o.newton.profile = true;
  st.SetLabel(st.range(1) ? "reuse" : "fresh");
  step_endpoint(st, model_named("chain" + std::to_string(st.range(0))), o);
}
BENCHMARK(BM_ChainBreakdown)->ArgsProduct({{10, 200, 1000}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The linear solvers on the same model: where to switch (choose_storage).
const hamilton::LinearSolver kSolvers[] = {
    hamilton::LinearSolver::Klu, hamilton::LinearSolver::Dense, hamilton::LinearSolver::Block};
const char* const kSolverNames[] = {"klu", "dense", "block"};

// range(0): N links (23 N unknowns); range(1): 0 = KLU, 1 = dense, 2 = block.
void BM_ChainStorage(benchmark::State& st) {
  HamiltonOptions o;
  o.newton.linear_solver = kSolvers[st.range(1)];
  st.SetLabel(kSolverNames[st.range(1)]);
  step_endpoint(st, model_named("chain" + std::to_string(st.range(0))), o);
}
BENCHMARK(BM_ChainStorage)->ArgsProduct({{1, 2, 3, 4, 6, 8}, {0, 1, 2}});

// The same for the scenes (bowl 4, S1 23, S2 46, S4 71 unknowns, UR5, Panda).
void BM_ModelStorage(benchmark::State& st) {
  HamiltonOptions o;
  o.newton.linear_solver = kSolvers[st.range(1)];
  st.SetLabel(std::string(kModels[st.range(0)]) + " " + kSolverNames[st.range(1)]);
  step_endpoint(st, model_named(kModels[st.range(0)]), o);
}
BENCHMARK(BM_ModelStorage)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0, 1, 2}});

// Block against KLU on long chains, fresh and modified Newton (dense is
// O(n^3) there). range(0): N links; range(1): 0 = KLU, 2 = block;
// range(2): modified Newton.
void BM_ChainSolver(benchmark::State& st) {
  HamiltonOptions o = endpoint_options(st.range(2) != 0);
  o.newton.linear_solver = kSolvers[st.range(1)];
  st.SetLabel(std::string(kSolverNames[st.range(1)]) + (st.range(2) ? " reuse" : " fresh"));
  step_endpoint(st, model_named("chain" + std::to_string(st.range(0))), o);
}
BENCHMARK(BM_ChainSolver)
    ->ArgsProduct({{1, 10, 100, 200, 1000, 10000}, {0, 2}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Steps `scheme` once per benchmark iteration, restarting at the end of the
// model's run (the midpoint scheme diverges later); newton_per_step counted,
// and impacts_per_step for a scheme that holds contacts.
void step_until_done(benchmark::State& st, const Model& model, hamilton::Scheme& scheme) {
  long impacts = 0;
  auto count_impacts = [&] {
    if (const hamilton::ContactTally* tally = scheme.contacts()) impacts += tally->impacts;
  };
  const StepCount c = step_loop(st, model, scheme, count_impacts);
  st.counters["newton_per_step"] = c.steps ? double(c.iterations) / double(c.steps) : 0.0;
  count_impacts();
  if (scheme.contacts())
    st.counters["impacts_per_step"] = c.steps ? double(impacts) / double(c.steps) : 0.0;
}

// --- a scene pays only for what it declares ---------------------------

// range(1): 0 = nothing declared, 1 = gravity (S3), 2-4 = gravity plus one
// effect on every hinge or rod pair. Same chain, same run: the step time of
// k against 1 is the declared effect's own cost.
const char* const kEffects[] = {"none", "gravity", "gravity+joint_springs", "gravity+joint_dampers",
                                "gravity+point_springs"};

hamilton::ChainEffects chain_effects(long which) {
  hamilton::ChainEffects e;
  e.gravity = which != 0;
  e.joint_springs = which == 2;
  e.joint_dampers = which == 3;
  e.point_springs = which == 4;
  return e;
}

void BM_EffectCost(benchmark::State& st) {
  static std::map<std::pair<long, long>, std::unique_ptr<Model>> cache;
  auto& slot = cache[{st.range(0), st.range(1)}];
  if (!slot)
    slot = std::make_unique<Model>(
        hamilton::make_chain_model(static_cast<int>(st.range(0)), chain_effects(st.range(1))));
  st.SetLabel(kEffects[st.range(1)]);
  // Newton's timers on: one assembly (residual and Jacobian) is where a
  // declared effect costs; the step time also holds the iteration count,
  // which differs when nothing moves the chain ("none" stays at rest).
  HamiltonOptions o;
  o.newton.profile = true;
  step_endpoint(st, *slot, o);
  st.counters["components"] =
      double(slot->system.potentials().size() + slot->system.forces().size());
}
BENCHMARK(BM_EffectCost)->ArgsProduct({{10, 100}, {0, 1, 2, 3, 4}})->Unit(benchmark::kMicrosecond);

// Contacts the same way, on the gravity chain of N = 10, one whole run of
// 2 s (2000 steps, the first 0.5 s free fall included) per measurement:
// without contacts, stepped as `auto` runs it (reduced) and on the
// augmented step the contact scheme wraps; with dead stops at [-4.2, 1.5]
// rad on the root hinge (it hangs and swings down, 0 is horizontal) and a
// ground 1.5 m below the pivot under every rod's end, never reached; with
// stops at +-0.5 rad and the ground 0.5 m below, which the chain falls
// onto. range(0): the variant.
void BM_ContactCost(benchmark::State& st) {
  struct Variant {
    const char* label;
    int stopped_hinges;
    double lower, upper;  // rad
    double ground;        // m below the pivot
  };
  static const Variant kVariants[] = {
      {"no contacts, default", 0, 0.0, 0.0, 0.0},      {"no contacts, augmented", 0, 0.0, 0.0, 0.0},
      {"root stops never reached", 1, -4.2, 1.5, 0.0}, {"ground never touched", 0, 0.0, 0.0, 1.5},
      {"root stop reached", 1, -0.5, 0.5, 0.0},        {"ground touched", 0, 0.0, 0.0, 0.5}};
  const Variant& v = kVariants[st.range(0)];
  static std::map<long, std::unique_ptr<Model>> cache;
  auto& slot = cache[st.range(0)];
  if (!slot) {
    hamilton::ChainEffects e;
    e.stopped_hinges = v.stopped_hinges;
    e.stop_lower = v.lower;
    e.stop_upper = v.upper;
    e.ground_depth = v.ground;
    slot = std::make_unique<Model>(hamilton::make_chain_model(10, e));
    slot->simulation.duration = 2.0;  // s, restarted after
  }
  st.SetLabel(v.label);
  hamilton::SchemeSpec spec;
  if (st.range(0) == 1) spec.formulation = "augmented";
  auto scheme = hamilton::make_scheme(slot->system, spec);
  step_until_done(st, *slot, *scheme);
}
BENCHMARK(BM_ContactCost)->DenseRange(0, 5)->Iterations(2000)->Unit(benchmark::kMillisecond);

// --- the bowl under every scheme --------------------------------------

void step_scheme(benchmark::State& st, const char* file, const char* scheme_name) {
  const Model& model = model_named(file);
  hamilton::SchemeSpec spec;
  spec.name = scheme_name;
  spec.formulation = "augmented";  // the schemes side by side, not the auto choice
  auto scheme = hamilton::make_scheme(model.system, spec);
  step_until_done(st, model, *scheme);
}

void BM_BowlEndpoint(benchmark::State& st) { step_scheme(st, "bowl.yaml", "endpoint"); }
void BM_BowlMidpoint(benchmark::State& st) { step_scheme(st, "bowl.yaml", "midpoint"); }
void BM_BowlImplicit(benchmark::State& st) { step_scheme(st, "bowl.yaml", "implicit"); }
void BM_BowlCvodeAdams(benchmark::State& st) { step_scheme(st, "bowl.yaml", "cvode"); }
void BM_BowlIda(benchmark::State& st) { step_scheme(st, "bowl.yaml", "ida"); }
BENCHMARK(BM_BowlEndpoint);
BENCHMARK(BM_BowlMidpoint);
BENCHMARK(BM_BowlImplicit);
BENCHMARK(BM_BowlCvodeAdams);
BENCHMARK(BM_BowlIda);

// --- reduced against augmented unknowns ------------------------------

const char* const kFormulationModels[] = {
    "S1_pendulum.yaml",   "S2_double_pendulum.yaml", "S4_fourbar.yaml", "S3_chain_N10.yaml",
    "S3_chain_N200.yaml", "urdf/ur5_robot.urdf",     "urdf/panda.urdf"};

// Jacobian and residual-only evaluations per step over the scheme's steps
// since its last initialize() (the last run).
void newton_work_counters(benchmark::State& st, const hamilton::NewtonProfile& p, long steps) {
  const double n = steps > 0 ? double(steps) : 1.0;
  st.counters["jacobians_per_step"] = double(p.jacobian_evaluations) / n;
  st.counters["residuals_per_step"] = double(p.residual_evaluations) / n;
}

// range(0): the model; range(1): 0 augmented, 1 reduced with Newton's
// matrix formed densely, 2 reduced along the tree (tree_recursion.hpp), 3
// reduced as `auto` would run it (the default options). No multipliers
// recovered into the state (a run that asks for no reactions).
void BM_Formulation(benchmark::State& st) {
  const char* file = kFormulationModels[st.range(0)];
  const Model& model = model_named(file);
  static const char* const kVariant[] = {"augmented", "reduced dense", "reduced tree",
                                         "reduced default"};
  st.SetLabel(std::string(file) + " " + kVariant[st.range(1)]);
  std::unique_ptr<hamilton::Scheme> scheme;
  if (st.range(1) == 0) {
    hamilton::SchemeSpec spec;
    spec.formulation = "augmented";
    spec.multipliers = false;
    scheme = hamilton::make_scheme(model.system, spec);
  } else {
    hamilton::ReducedOptions o;
    o.recover_multipliers = false;
    if (st.range(1) == 1) o.recursive = false;
    if (st.range(1) == 2) o.recursive_minimum = 0;
    scheme = std::make_unique<hamilton::ReducedScheme>(model.system, o);
  }
  step_until_done(st, model, *scheme);
  if (const auto* r = dynamic_cast<const hamilton::ReducedScheme*>(scheme.get())) {
    st.counters["unknowns"] = r->unknown_count();
    newton_work_counters(st, r->newton_profile(), r->internal_steps());
  }
  if (const auto* a = dynamic_cast<const HamiltonScheme*>(scheme.get()))
    st.counters["unknowns"] = a->unknown_count();
}
BENCHMARK(BM_Formulation)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMicrosecond);

// The reduced step's Newton policies on the same scenes (default options
// otherwise). range(0): the model; range(1): 0 the default, 1 every solve
// polished and nothing carried across steps (the default before
// ReducedOptions::skip_settled_polish and carry_factorization), 2 full
// Newton (besides, a fresh Jacobian at every iterate: reuse_rate 0), 3 the
// factorization kept across steps while it shrinks the residual tenfold
// (reuse_jacobian), 4 the exact Jacobian (the dP/dq terms).
void BM_ReducedNewton(benchmark::State& st) {
  const char* file = kFormulationModels[st.range(0)];
  static const char* const kPolicy[] = {"default", "polished, none carried", "full Newton",
                                        "kept across steps", "exact Jacobian"};
  st.SetLabel(std::string(file) + " " + kPolicy[st.range(1)]);
  hamilton::ReducedOptions o;
  o.recover_multipliers = false;
  if (st.range(1) == 1 || st.range(1) == 2) {
    o.skip_settled_polish = false;
    o.carry_factorization = false;
  }
  if (st.range(1) == 2) o.newton.reuse_rate = 0.0;
  if (st.range(1) == 3) o.newton.reuse_jacobian = true;
  if (st.range(1) == 4) o.exact_jacobian = true;
  hamilton::ReducedScheme scheme(model_named(file).system, o);
  step_until_done(st, model_named(file), scheme);
  newton_work_counters(st, scheme.newton_profile(), scheme.internal_steps());
}
BENCHMARK(BM_ReducedNewton)
    ->ArgsProduct({{0, 1, 2, 3, 5, 6}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
