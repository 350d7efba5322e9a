// Per-step cost of the schemes on models loaded from models/.
// Reported: time per step (the benchmark's iteration is one step) and
// Newton iterations per step as a counter.

#include <benchmark/benchmark.h>

#include "model/load_model.hpp"
#include "schemes/scheme_factory.hpp"

namespace {

void step_model(benchmark::State& st, const char* file, const char* scheme_name) {
  const hamilton::Model model = hamilton::load_model(std::string(HAMILTON_MODELS_DIR) + "/" + file);
  hamilton::SchemeSpec spec;
  spec.name = scheme_name;
  auto scheme = hamilton::make_scheme(model.system, spec);
  scheme->initialize(model.initial.state);
  const double h = model.simulation.dt;
  long iterations = 0, steps = 0;
  const double t_end = model.simulation.duration;
  for (auto _ : st) {
    // Stay within the model's run (the midpoint scheme diverges later);
    // restarting costs one initialisation per run, amortised over its steps.
    if (scheme->state().t + h > t_end) scheme->initialize(model.initial.state);
    const hamilton::StepReport r = scheme->advance(h);
    if (!r.ok()) {
      st.SkipWithError(r.reason.c_str());
      break;
    }
    iterations += r.newton_iterations;
    ++steps;
  }
  st.counters["newton_per_step"] = steps ? double(iterations) / double(steps) : 0.0;
}

void BM_BowlEndpoint(benchmark::State& st) { step_model(st, "bowl.yaml", "endpoint"); }
void BM_BowlMidpoint(benchmark::State& st) { step_model(st, "bowl.yaml", "midpoint"); }
void BM_BowlImplicit(benchmark::State& st) { step_model(st, "bowl.yaml", "implicit"); }
void BM_BowlCvodeAdams(benchmark::State& st) { step_model(st, "bowl.yaml", "cvode"); }
void BM_BowlIda(benchmark::State& st) { step_model(st, "bowl.yaml", "ida"); }

}  // namespace

BENCHMARK(BM_BowlEndpoint);
BENCHMARK(BM_BowlMidpoint);
BENCHMARK(BM_BowlImplicit);
BENCHMARK(BM_BowlCvodeAdams);
BENCHMARK(BM_BowlIda);
BENCHMARK_MAIN();
