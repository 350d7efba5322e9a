#pragma once
// A loaded model: the finalized System, its consistent initial state and the
// run settings the file asked for. Independent of the file format, so that
// the YAML and (later) URDF loaders and code-built models share it.

#include <optional>
#include <string>

#include "hamilton/initial_conditions.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/simulator.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// The `simulation:` block; every field has a default, so a model may omit it.
struct SimulationSettings {
  std::string scheme = "endpoint";  ///< endpoint | midpoint | implicit | cvode | ida
  double dt = 1e-3;                 ///< s; the output interval for cvode and ida
  double duration = 1.0;            ///< s
  double energy_scale = 0.0;        ///< J; <= 0: |E0|
  InconsistentPolicy initial_conditions = InconsistentPolicy::Project;
  NewtonOptions newton;
  std::string cvode_method = "adams";  ///< adams | bdf
  std::optional<double> rtol, atol;    ///< cvode and ida; unset: the scheme's defaults
  StepReduction step_reduction;        ///< halve and retry a failed step; off by default
};

struct Model {
  Model() = default;
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  std::string name;
  std::string description;
  std::string source;             ///< the file path, or the label given to the string loader
  System system;                  ///< finalized
  InitialState initial;           ///< consistent: satisfies g = 0 and G v + g_t = 0
  ConsistencyReport consistency;  ///< how far the given values had to move
  SimulationSettings simulation;
};

}  // namespace hamilton
