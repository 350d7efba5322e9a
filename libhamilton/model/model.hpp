#pragma once
// A loaded model: the finalized System, its consistent initial state and the
// run settings the file asked for. Independent of the file format, so that
// the YAML and (later) URDF loaders and code-built models share it.

#include <optional>
#include <string>

#include "geometry.hpp"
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
  InconsistentPolicy initial_conditions = InconsistentPolicy::Project;  ///< project | refuse
  NewtonOptions newton;  ///< the `newton:` block (tolerances, linear solver, modified Newton)
  std::string cvode_method = "adams";  ///< adams | bdf
  std::string ida_form = "index2";     ///< index2 | ggl
  std::optional<double> rtol, atol;    ///< cvode, ida, adaptive endpoint; unset: defaults
  StepReduction step_reduction;        ///< halve and retry a failed step; off by default
  std::optional<int> order;            ///< endpoint: 2, 4, 6 or 8; unset: 2 (adaptive: 4)
  bool adaptive = false;               ///< endpoint: adaptive step size (rtol, atol)
  std::string formulation = "auto";    ///< endpoint: auto | augmented | reduced
};

/// A loaded (or built) model: the system, its consistent initial state, its settings.
struct Model {
  Model() = default;
  Model(Model&&) = default;             ///< movable (a System owns its components)
  Model& operator=(Model&&) = default;  ///< movable

  std::string name;               ///< the file's `name:` (or the file name)
  std::string description;        ///< the file's `description:`
  std::string source;             ///< the file path, or the label given to the string loader
  System system;                  ///< finalized
  InitialState initial;           ///< consistent: satisfies g = 0 and G v + g_t = 0
  ConsistencyReport consistency;  ///< how far the given values had to move
  SimulationSettings simulation;  ///< the `simulation:` block
  ModelGeometry geometry;         ///< what the bodies look like (for drawing only)
};

}  // namespace hamilton
