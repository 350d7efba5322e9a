#pragma once
// The endpoint step with unilateral rows: contacts and joint limits
// (docs/theory.md, unilateral constraints). It wraps HamiltonScheme, whose
// unilateral rows it switches between active (gap held at zero, lambda >= 0)
// and inactive (lambda = 0), and adds what a one-sided row needs:
//
// - the active set at step ends: a row whose multiplier comes out negative is
//   released and the step taken again;
// - dependent rows (a box on four corners): a row in contact whose gradient
//   lies in the span of the rows solved for is implied (UnilateralMode::
//   Implied: held by them, lambda = 0), so the step's matrix stays regular;
//   a row pulling in the split so chosen is released only when no split of
//   the same forces has every contact pushing (else that split's rows are
//   the ones solved for);
// - impacts located inside the step: when an inactive row's gap would end
//   below zero, the step is re-solved from its start at sizes s found by the
//   Illinois method on s -> phi(q2(s)) until the gap is zero to round-off;
// - the impact law at that instant: Newton's restitution, an M-orthogonal
//   velocity jump inside the held rows' velocity space (impact_law.hpp),
//   applied one contact at a time (sequential impulses) until no touching
//   row approaches; then the rest of the step.
//
// A system without unilateral rows is never wrapped (make_scheme), so it
// pays nothing for this.

#include <memory>
#include <string>
#include <vector>

#include "hamilton/coulomb_friction.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/impact_law.hpp"

namespace hamilton {

class SaddlePointSystem;

/// Tolerances of the active set and the impact law.
struct ContactOptions {
  /// A gap within this (m, through Constraint::gap_scale) counts as touching;
  /// an inactive row ending a step deeper than it is an impact to locate.
  double touch_tolerance = 1e-12;
  /// An impact approaching slower than this (m/s, or rad/s for a limit) is
  /// plastic and the row stays in contact: no endless ever-smaller bounces.
  double rest_speed = 1e-3;
  /// Most impacts and releases within one step before it is a failure.
  int max_events_per_step = 10000;
};

/// One impact: what the restitution law was given and what it did.
struct ImpactEvent {
  double time = 0.0;          ///< s
  int row = -1;               ///< unilateral row (System::unilateral_origin)
  double approach_speed = 0;  ///< -g v_T before (impact_law.hpp), m/s (or rad/s), > 0
  double restitution = 0;     ///< e applied (0 when it came to rest)
  double kinetic_before = 0;  ///< J
  double kinetic_after = 0;   ///< J
  double predicted_loss = 0;  ///< J, (1 - e^2)/2 (g v_T)^2 / W (impact_law.hpp)
  bool came_to_rest = false;  ///< slower than rest_speed: plastic, row active
};

/// What the unilateral rows did over a run.
struct ContactTally {
  long impacts = 0;                 ///< velocity jumps applied
  long rests = 0;                   ///< of them, plastic ones that began a resting contact
  long releases = 0;                ///< active rows released (lambda would turn negative)
  double impact_loss = 0.0;         ///< J, kinetic energy the impacts took (>= 0 up to round-off)
  double friction_work = 0.0;       ///< J, work Coulomb friction took (>= 0; coulomb_friction.hpp)
  long slides = 0, sticks = 0;      ///< friction mode switches: stick -> slide, slide -> stick
  double min_gap = 0.0;             ///< m, the smallest gap at a step end (negative: penetration)
  std::vector<ImpactEvent> events;  ///< the first kMaxEvents impacts
  static constexpr std::size_t kMaxEvents = 100000;
};

class ContactScheme final : public Scheme {
 public:
  ContactScheme(const System& system, const HamiltonOptions& options, ContactOptions contact = {});
  ~ContactScheme() override;

  std::string_view name() const override { return step_.name(); }
  std::string description() const override;
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return step_.state(); }
  long internal_steps() const override { return step_.internal_steps(); }
  const EnergyAccount* energy_account() const override { return step_.energy_account(); }
  const ContactTally* contacts() const override { return &tally_; }
  const HamiltonScheme& step() const { return step_; }

 private:
  double gap_m(int row, const Vector& phi) const;
  void compute_gaps(const State& s, Vector& phi) const;
  Matrix unilateral_jacobian(const State& s) const;
  Matrix kept_bilateral_rows(const State& s) const;
  Matrix held_rows(const State& s, const Matrix& unilateral_jacobian, int except = -1) const;
  void compute_rates(const State& s, Vector& rate);
  // The impact law of the rows held now (the kept bilateral ones and the
  // active unilateral ones): sparse when those unilateral rows are among the
  // last independent selection, dense (tolerating dependent rows) otherwise.
  ImpactLaw impact_law(const State& s, const Matrix& unilateral_jacobian);
  // Among the rows in contact (active, held or implied), the step solves for
  // an independent set, the rest are implied (docs/theory.md).
  void select_independent_rows(const State& s);
  void imply_touching_gaps(const State& s, const Matrix& unilateral_jacobian);
  bool implied_gap_in_contact() const;
  // Whether the gaps in contact (taken and implied) can carry the step's
  // contact forces with none pulling (a non-negative least-squares split of
  // the same generalized force); its loaded gaps in `support` if so.
  bool pushing_split(const State& s, std::vector<int>& support) const;
  // The active gap to release after a step of size h from `start`: the one
  // whose force, without the impulse that flips the velocity defect, pulls
  // hardest; -1 when none pulls.
  int hardest_pull(double h, const State& start) const;
  // Whether an inactive gap ends the step just taken below -touch_tolerance.
  bool ends_penetrating();
  // Whether gap `row`, inactive, is below -touch_tolerance in `phi`.
  bool penetrates(int row, const Vector& phi) const;
  StepReport solve_with_active_set(double h, const HamiltonScheme::Checkpoint& start);
  StepReport locate_impact(double h, const HamiltonScheme::Checkpoint& start,
                           const std::vector<int>& rows);
  void resolve_impacts();
  void apply_impulse(const ImpactLaw& law, const Vector& v_tangential, int row,
                     const Vector& gradient, double e);
  // apply_impulse without the tally
  ImpactEvent velocity_jump(const ImpactLaw& law, const Vector& v_tangential, int row,
                            const Vector& gradient, double e);
  void stop_held_tangents();
  void record_start_modes();  // the modes a (sub-)step starts from
  bool is_gap(int row) const { return !friction_.is_tangent(row); }

  const System& system_;
  HamiltonScheme step_;
  CoulombFriction friction_;  // the frictional contacts' tangential rows
  ContactOptions options_;
  ContactTally tally_;
  HamiltonScheme::Checkpoint start_, best_;
  Vector phi_, rate_;
  std::vector<double> scale_;  // gap_scale per row
  std::vector<double> restitution_;
  std::vector<char> held_;  // per row: pressed in during this step, not released again
  std::vector<UnilateralMode> start_modes_;  // per row, at the start of the (sub-)step
  Vector start_slip_;                        // |G v| per row there (with friction)
  std::vector<UnilateralMode> selected_;     // the modes the last row selection left
  std::vector<int> gap_priority_;            // gaps the row selection takes first
  FactoredMass mass_;                        // M, for the impact law
  std::vector<bool> kept_bilateral_;         // bilateral rows not dependent (set at start)
  // [M H^T; H 0] over the kept bilateral rows and every unilateral row (the
  // ones not held released): the sparse impact law's system.
  std::unique_ptr<SaddlePointSystem> saddle_;
};

}  // namespace hamilton
