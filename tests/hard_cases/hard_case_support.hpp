#pragma once
// Shared pieces of the hard-case suite (docs/stability.md): run lengths for
// the CI, sanitizer and full variants, model loading, and the measured
// numbers printed as "[stability] case: key = value" lines that
// docs/stability.md quotes.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "hamilton/reduced_scheme.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/sanitizers.hpp"

namespace hamilton::hard {

inline constexpr bool kSanitized = HAMILTON_TEST_UNDER_ASAN;

// HAMILTON_STABILITY_FULL=1 (the `stability-full` CTest label) runs every
// case at its full length.
inline bool full_length() {
  const char* v = std::getenv("HAMILTON_STABILITY_FULL");
  return v && std::string(v) == "1";
}

// The simulated time of a case: full, the CI length, or under the
// sanitizers (about 80 times slower) `sanitized`, by default a twentieth of
// the CI length.
inline double run_length(double ci, double full, double sanitized = 0.0) {
  if (full_length()) return full;
  if (!kSanitized) return ci;
  return sanitized > 0.0 ? sanitized : ci / 20.0;
}

inline std::string model_path(const std::string& relative) {
  return std::string(HAMILTON_MODELS_DIR) + "/" + relative;
}

inline std::string read_text(const std::string& relative) {
  std::ifstream f(model_path(relative));
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Replaces the first occurrence of `from` in `text` (the case must exist).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the model text";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline void report(const std::string& name, const std::string& key, double value) {
  std::printf("[stability] %s: %s = %.6g\n", name.c_str(), key.c_str(), value);
  ::testing::Test::RecordProperty(key, std::to_string(value));
}

// With HAMILTON_STABILITY_SERIES_DIR set, cases write their time series
// there (for the plots in docs/stability/); otherwise nothing is written.
class SeriesFile {
 public:
  SeriesFile(const std::string& name, const std::string& header) {
    if (const char* dir = std::getenv("HAMILTON_STABILITY_SERIES_DIR")) {
      f_ = std::make_unique<std::ofstream>(std::string(dir) + "/" + name + ".csv");
      *f_ << header << "\n";
    }
  }
  bool enabled() const { return f_ != nullptr; }
  std::ostream& row() { return *f_; }

 private:
  std::unique_ptr<std::ofstream> f_;
};

// Writes t, dE and max |g| every `every` steps.
class EnergyConstraintSeries final : public Observer {
 public:
  EnergyConstraintSeries(const std::string& name, long every)
      : file_(name, "t,dE,g"), every_(every) {}
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator&) override {
    if (file_.enabled() && ++count_ % every_ == 0)
      file_.row() << s.t << ',' << sample.energy_change << ',' << sample.position_error << "\n";
  }

 private:
  SeriesFile file_;
  long every_;
  long count_ = 0;
};

struct Outcome {
  RunSummary summary;
  std::string description;
};

// The variant: "", order4, adaptive or reduced.
inline std::string hard_case_step() {
  const char* v = std::getenv("HAMILTON_HARD_CASE_STEP");
  return v ? v : "";
}

// Runs `model` with its own settings and the given scheme, dt and duration.
// The scheme of a case: the augmented endpoint step (pinned: the default,
// auto, would pick the reduced one on small trees). HAMILTON_HARD_CASE_STEP=
// order4 | adaptive | reduced: the same cases on the composed 4th-order
// step, adaptive, or on the reduced unknowns (CMakeLists.txt here).
inline SchemeSpec hard_case_spec(const Model& model, const std::string& scheme) {
  SchemeSpec spec;
  spec.name = scheme;
  spec.formulation = "augmented";
  spec.newton = model.simulation.newton;
  if (const std::string v = hard_case_step(); scheme == "endpoint") {
    if (v == "order4") spec.order = 4;
    if (v == "adaptive") spec.adaptive = true;
    if (v == "reduced") spec.formulation = "reduced";  // reduced_scheme.hpp
  }
  return spec;
}

// Under HAMILTON_HARD_CASE_STEP=reduced, a model the reduced step serves
// (rigid bodies, bilateral rows: reduced_scheme.hpp) must run on it; the
// others (particles, contacts) run augmented, as the factory warns.
inline void expect_the_variant_runs(const Model& model, const std::string& scheme,
                                    const Scheme& made) {
  if (hard_case_step() != "reduced" || scheme != "endpoint") return;
  const bool served = reduced_not_applicable(model.system).empty();
  EXPECT_EQ(made.description().find("reduced") != std::string::npos, served) << made.description();
}

// Newton solves in one endpoint step of the variant: 1, the composition's 5
// sub-steps, or 3 x 5 for an adaptive step (whole and two halves).
inline int newton_solves_per_step() {
  const std::string step = hard_case_step();
  return step == "order4" ? 5 : step == "adaptive" ? 15 : 1;
}

inline Outcome run(const Model& model, const std::string& scheme, double dt, double duration,
                   Observer* observer = nullptr, StepReduction reduction = {}) {
  const SchemeSpec spec = hard_case_spec(model, scheme);
  auto s = make_scheme(model.system, spec);
  expect_the_variant_runs(model, scheme, *s);
  RunOptions o;
  o.dt = dt;
  o.duration = duration;
  o.energy_scale = model.simulation.energy_scale;
  o.step_reduction = reduction;
  Outcome out;
  out.summary = simulate(model.system, *s, model.initial.state, o, observer);
  out.description = s->description();
  return out;
}

inline std::string failure_reason(const RunSummary& s) {
  return s.failure ? s.failure->reason : std::string("completed");
}

}  // namespace hamilton::hard
