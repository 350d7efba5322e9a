#pragma once
// The embedding API: one object that owns a model (built in code or loaded
// from YAML/URDF) and a scheme, steps it under the host's control, and reads
// and sets its state. docs/api.md is the guided tour.
//
// Numerical outcomes are values: step() and run() return a StepResult whose
// reason is the text the command line prints for the same failure
// (step_failure.hpp). Exceptions (ModelError) are for invalid input and
// misuse only: an unknown body or joint name, a state of the wrong size, a
// zero step, a scheme that cannot run the model.
//
// Threads: a Simulation touches no global mutable state; several may run in
// parallel threads, each on its own Simulation (tests/test_api_threads.cpp).
// One Simulation is not to be used from two threads at once.

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hamilton/errors.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/reaction_forces.hpp"
#include "hamilton/simulator.hpp"
#include "model/load_model.hpp"
#include "model/model.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton {

/// How a Simulation steps.
struct SimulationOptions {
  SchemeSpec scheme;             ///< scheme name ("endpoint" default), Newton and SUNDIALS settings
  double dt = 1e-3;              ///< s, the step of step() and run(); cvode/ida: output interval
  double energy_scale = 0.0;     ///< J, for relative energy changes; <= 0: |E0|
  double energy_limit = 0.0;     ///< stop with Diverged once |dE| / scale exceeds it; 0: never
  StepReduction step_reduction;  ///< halve and retry a failed step (off by default), as `run`
  /// state() (and run()'s observers) report the velocities projected
  /// M-orthogonally onto the velocity constraint; the scheme's own state is
  /// untouched (`run --project-velocities`).
  bool project_velocities = false;
  /// When set (from any thread: an atomic load before every step), run()
  /// stops before its next step with status Interrupted. Not owned; the
  /// host keeps it alive and clears it before the next run().
  const std::atomic<bool>* cancel = nullptr;
};

/// The outcome of step() or of the last step of run(): Ok, or why not.
struct StepResult {
  StepStatus status = StepStatus::Ok;
  std::string reason;         ///< empty when Ok; otherwise the CLI's one-line reason
  int newton_iterations = 0;  ///< linear solves of the step (0 for SUNDIALS)
  long step_reductions = 0;   ///< halvings during this step (step reduction on)
  bool ok() const { return status == StepStatus::Ok; }
};

/// The outcome of run().
struct RunResult {
  StepResult last;  ///< the last step taken: Ok, or the failure that ended the run
  long steps = 0;   ///< steps completed by this call
  bool completed() const { return last.ok(); }
};

/// A body's pose and velocity in world coordinates. For a rigid body the
/// position and velocity are of its body frame's origin; for a particle,
/// of the particle (orientation identity, no angular velocity).
struct BodyState {
  Vector3 position = Vector3::Zero();          ///< m, world
  Matrix3 orientation = Matrix3::Identity();   ///< columns: body axes in world
  Vector3 velocity = Vector3::Zero();          ///< m/s, world
  Vector3 angular_velocity = Vector3::Zero();  ///< rad/s, world
};

/// A joint's own coordinates (a revolute joint's angle, a prismatic joint's
/// displacement, ...) and their rates.
struct JointState {
  std::vector<std::string> names;  ///< e.g. {"angle"}
  Vector position;                 ///< rad or m
  Vector rate;                     ///< rad/s or m/s
};

/// The embedding API: a model loaded or built in code, stepped by the host,
/// with state, energy, residuals and joint reactions to read between steps
/// (docs/api.md).
class Simulation {
 public:
  /// A model built in code: `system` (finalized here if it is not yet) from
  /// `initial`, made consistent with the constraints by `policy` (free
  /// coordinates solved for, the rest projected or refused). Throws ModelError.
  Simulation(System system, InitialState initial, SimulationOptions options = {},
             InconsistentPolicy policy = InconsistentPolicy::Refuse);
  /// A loaded model (load_model(), load_yaml_model_from_string(), ...); the
  /// options default to the model's `simulation:` block.
  explicit Simulation(Model model, std::optional<SimulationOptions> options = std::nullopt);
  /// Loads a YAML (.yaml, .yml) or URDF (.urdf) file; throws ModelFileError.
  static Simulation load(const std::string& path,
                         std::optional<SimulationOptions> options = std::nullopt);
  /// The options a model's `simulation:` block asks for.
  static SimulationOptions options_of(const Model& model);

  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  /// The model (its System is finalized and immutable).
  const Model& model() const;
  /// The system being simulated.
  const System& system() const;
  /// The scheme, e.g. for its description().
  const Scheme& scheme() const;
  /// The options in use.
  const SimulationOptions& options() const;

  /// Advances by options().dt seconds.
  StepResult step();
  /// Advances by h seconds (a Hamilton's-law step of any size; h < 0 steps
  /// backward, endpoint and midpoint only: the step is symmetric, so step(h)
  /// then step(-h) returns to the state to round-off). With
  /// options().step_reduction enabled a failed step is retried in sub-steps
  /// of dt / 2^k, exactly as the command line's `run` does.
  StepResult step(double h);
  /// Steps of options().dt until time() == t_end (s; the last step is
  /// shortened to land on it; the times from the step index), stopping at
  /// the first failed step or when options().cancel is set. With an
  /// observer: on_start() first, then on_step() after every step, with
  /// metrics accumulated over this run (a CsvWriter writes a trajectory).
  RunResult run(double t_end, Observer* observer = nullptr);

  /// s, the time of the current state.
  double time() const;
  /// Steps completed since construction or the last set_state().
  long steps() const;
  /// The current state: t (s), q, v (system coordinates), lambda
  /// (multipliers); v projected onto the velocity constraint with
  /// options().project_velocities.
  const State& state() const;
  /// Replaces the state (t, q, v; lambda is recomputed) after making it
  /// consistent with the constraints by `policy`; restarts the scheme and
  /// the energy reference. Throws ModelError for wrong sizes, non-finite
  /// values, or (Refuse) a state off the constraints.
  ConsistencyReport set_state(const State& s,
                              InconsistentPolicy policy = InconsistentPolicy::Project);

  /// J, the total energy T + V of the current state.
  double energy() const;
  /// J, the energy at construction or at the last set_state().
  double initial_energy() const;
  /// (E - E0) / energy scale: the relative energy change.
  double energy_change() const;
  /// J since construction or the last set_state(): the work the
  /// non-conservative elements did as the steps apply it, dissipated and
  /// supplied by loads and drives (docs/theory.md, energy accounts); zeros
  /// for a scheme that keeps no account (implicit, cvode, ida).
  EnergyAccount work() const;
  /// (E - E0 + dissipated - supplied) / energy scale of the scheme's own
  /// state: zero to round-off for the endpoint schemes, whatever the model.
  double energy_balance() const;
  /// g(q, t) per constraint row, in the rows' units (m for point rows).
  Vector position_residuals() const;
  /// G v + g_t per row (m/s for point rows).
  Vector velocity_residuals() const;

  /// Pose and velocity of body `name`; throws ModelError for an unknown name.
  BodyState body_state(const std::string& name) const;
  /// Writes body `name`'s pose and velocity into `s` (a state for set_state()).
  /// Throws ModelError for an unknown name or a body type without a pose.
  void set_body_state(State& s, const std::string& name, const BodyState& b) const;
  /// Coordinates and rates of joint `name`; throws ModelError for an unknown
  /// name or a joint without joint coordinates (point_on_surface).
  JointState joint_state(const std::string& name) const;
  /// Moves the system to joint `name`'s coordinates `s.position` (rad or m)
  /// and rates `s.rate` (rad/s or m/s), one entry per joint coordinate, an
  /// empty vector: not held (names ignored; joint_state() gives a template).
  /// The state is made consistent from the current one with these held
  /// (other joints follow, M-weighted least change), then the scheme and
  /// the energy reference restart. Throws ModelError naming the joint for an
  /// unknown name, a joint without coordinates, a wrong count, a non-finite
  /// value or a target the mechanism cannot reach; the state is then unchanged.
  ConsistencyReport set_joint_state(const std::string& name, const JointState& s);
  /// The same for several joints at once (all held together: give every
  /// joint of a chain whose coordinates should stay as they are).
  ConsistencyReport set_joint_states(const std::map<std::string, JointState>& joints);

  /// The wrench every joint transmits (reaction_forces.hpp), from the last
  /// step's multipliers; before the first step, from the index-1 multipliers
  /// of the state. Throws ModelError for a scheme without multipliers
  /// (implicit eliminates the constraint).
  std::vector<JointReaction> reactions() const;
  /// The wrench joint `name` transmits; throws ModelError for an unknown name.
  JointReaction reaction(const std::string& joint) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  explicit Simulation(std::unique_ptr<Impl> impl);
};

}  // namespace hamilton
