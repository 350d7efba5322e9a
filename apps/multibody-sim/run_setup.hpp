#pragma once
// What `run` and `study` share: a model's simulation settings with the
// command line's overrides applied.

#include <optional>
#include <string>

#include "hamilton/simulator.hpp"
#include "model/model.hpp"
#include "schemes/scheme_factory.hpp"

namespace msim {

struct Overrides {
  std::optional<std::string> scheme;
  std::optional<double> dt;
  std::optional<double> duration;
  std::optional<double> energy_limit;
  std::optional<std::string> cvode_method;
  std::optional<std::string> ida_form;
  std::optional<double> rtol;
  std::optional<double> atol;
  std::optional<int> order;
  bool adaptive = false;  // on, or the model's simulation.adaptive
  std::optional<std::string> formulation;
};

hamilton::SchemeSpec scheme_spec(const hamilton::Model& model, const Overrides& o);
// Throws ModelError naming the model and the options for a dt and duration
// that do not make a run (hamilton::step_count).
hamilton::RunOptions run_options(const hamilton::Model& model, const Overrides& o);

}  // namespace msim
