#pragma once
// Consistent initial conditions: a given state is made to satisfy the
// position constraints g(q, t0) = 0 and the velocity constraints
// G v + g_t = 0. Coordinates marked free are solved for (the bowl's z0 and
// w0); when none is free, the state is projected, M-weighted and minimum
// norm, and the report says how far it moved.

#include <memory>
#include <string>
#include <vector>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// A state as given, with the coordinates the constraints are to solve for.
struct InitialState {
  State state;                      ///< t (s), q, v as given; consistent after make_consistent()
  std::vector<bool> position_free;  ///< per coordinate; empty: none free
  std::vector<bool> velocity_free;  ///< per rate; empty: none free
};

enum class InconsistentPolicy { Project, Refuse };

/// What make_consistent() found and did.
struct ConsistencyReport {
  double position_residual_before = 0.0;  ///< max |g| as given
  double velocity_residual_before = 0.0;  ///< max |G v + g_t| as given
  double position_moved = 0.0;            ///< max |dq| over coordinates that were given
  double velocity_moved = 0.0;            ///< max |dv| over rates that were given
  int iterations = 0;                     ///< Newton iterations of the position projection
  /// When given values moved: the row most violated as given ("joint 'j'
  /// (row)"), and the coordinate and the rate that moved most ("link.x").
  std::string worst_row, most_moved_position, most_moved_velocity;
  /// True when a given coordinate or rate had to move.
  bool moved_given_values() const { return position_moved > 0.0 || velocity_moved > 0.0; }
  /// "; most: 'link.x', 'link.x_dot'; most violated as given: joint 'j' (row)",
  /// for the warnings that say values moved (empty when none did).
  std::string where_moved() const;
};

/// A constraint held, beside the system's own, only while a state is made
/// consistent: a joint coordinate at a target value and rate (a prescribed
/// motion through the target, effects/joint_targets.hpp builds them). The
/// given poses are then only the starting guess of the position Newton.
struct HeldRow {
  std::shared_ptr<const Constraint> constraint;  ///< dofs assigned (after System::finalize())
  bool in_positions = true;                      ///< g(q, t0) = 0 joins the position projection
  bool in_velocities = true;                     ///< G v + g_t = 0 joins the velocity projection
  std::string position_target;                   ///< for errors: "joint 'crank': angle 3.5 rad"
  std::string velocity_target;                   ///< "joint 'crank': angle rate 2 rad/s"
  /// Joins the position projection (positions) or the velocity projection.
  bool in_projection(bool positions) const { return positions ? in_positions : in_velocities; }
};

/// Throws ModelError when the constraints cannot be satisfied (with held
/// rows: naming the held targets), or when the given values would have to
/// move and the policy is Refuse. The projections solve sparse saddle-point
/// systems [M G^T; G 0] (O(n) for a chain).
ConsistencyReport make_consistent(const System& system, InitialState& init,
                                  InconsistentPolicy policy, double tolerance = 1e-13,
                                  const std::vector<HeldRow>& held = {});

class SaddlePointSystem;

/// Velocity projected onto the constraint tangent space, M-orthogonally:
/// v - M^-1 G^T (G M^-1 G^T)^-1 (G v + g_t), by a sparse saddle-point solve
/// (O(n) for a chain); redundant loop rows, found at the first state, are
/// left out. Diagnostics, not the step.
class VelocityProjector {
 public:
  /// Builds the sparse saddle point of `system` (once).
  explicit VelocityProjector(const System& system);
  ~VelocityProjector();
  /// The projected velocity (NaN where the constraints lost rank), valid until the next call.
  const Vector& project(const State& s);
  /// G v + g_t at the state of the last project() call.
  const Vector& velocity_residual() const { return residual_; }

 private:
  const System& system_;
  std::unique_ptr<SaddlePointSystem> kkt_;
  Vector projected_, residual_, g_t_, y_, dv_, zero_;
};

}  // namespace hamilton
