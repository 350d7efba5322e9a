#pragma once
// The metrics of docs/theory.md, metrics (paper Eqs. 40-43), sampled at every
// reported state: relative energy change dE_i = (E_i - E_0) / E_s, the
// position constraint max_r |g_r(q_i)| and the velocity constraint
// max_r |G v + g_t|, each as rms (conventional: sqrt(sum x_i^2 / N)), norm
// (sqrt(sum x_i^2), the paper's ||.||), max |.| and final value; and the
// energy balance (E_i - E_0 + dissipated - supplied) / E_s of the work the
// non-conservative elements did (energy_account.hpp), on which the energy
// growth onset is judged.

#include <limits>
#include <optional>

#include "hamilton/energy_account.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// Statistics of one metric's time series.
struct SeriesStats {
  long count = 0;            ///< samples
  double sum_squares = 0.0;  ///< sum x_i^2
  double max_abs = 0.0;      ///< max |x_i|
  double final = 0.0;        ///< the last sample
  /// Adds one sample.
  void add(double x);
  /// sqrt(sum x_i^2 / N).
  double rms() const;
  /// sqrt(sum x_i^2), the paper's ||.||.
  double norm() const;
};

/// One sampled state's diagnostics.
struct Sample {
  double energy = 0.0;                   ///< E = T + V, J
  double energy_change = 0.0;            ///< dE, relative to the energy scale
  double energy_projected_change = 0.0;  ///< dE after projecting v onto the constraint tangent
  double position_error = 0.0;           ///< max |g|
  double velocity_error = 0.0;           ///< max |G v + g_t|
  double dissipated = 0.0;  ///< J since the start: taken out by dampers, drag, friction, impacts
  double supplied = 0.0;    ///< J since the start: work done by loads and drives
  /// (E - E_0 + dissipated - supplied), relative to the energy scale: zero
  /// to round-off when the work is the step's own (dE when nothing works).
  double balance = 0.0;
};

/// Samples the metrics of every reported state of a run.
class MetricsAccumulator {
 public:
  /// energy_scale <= 0: use |E_0| (falls back to 1 J when E_0 = 0, with a warning).
  MetricsAccumulator(const System& system, double energy_scale);
  /// Takes E_0 (and the scale) from the initial state, and the scheme's
  /// energy account there (Scheme::energy_account(); nullptr: it keeps none).
  void start(const State& s0, const EnergyAccount* account = nullptr);
  /// Measures one state, adds it to the series and returns it. `account` is
  /// the scheme's (the same as at start()); nullptr: the work is estimated
  /// from consecutive observed states, each pair taken as one step
  /// (StepWorkMeter), second order in their interval (the baselines).
  Sample observe(const State& s, const EnergyAccount* account = nullptr);

  /// J, the scale of the relative energy changes.
  double energy_scale() const { return scale_; }
  /// J, E_0.
  double initial_energy() const { return E0_; }
  /// Relative energy change over the samples.
  const SeriesStats& energy() const { return energy_; }
  /// The same with v projected onto the constraint tangent space.
  const SeriesStats& energy_projected() const { return energy_projected_; }
  /// max |g| (m) over the samples.
  const SeriesStats& position() const { return position_; }
  /// max |G v + g_t| (m/s) over the samples.
  const SeriesStats& velocity() const { return velocity_; }
  /// The relative energy balance over the samples.
  const SeriesStats& balance() const { return balance_; }
  /// J, the work since start() of the last sample: dissipated and supplied.
  const EnergyAccount& work() const { return work_; }
  /// Sample state r as g values (signed), for CSV output.
  const Vector& last_constraints() const { return g_; }
  /// G v + g_t of the last sample, per row.
  const Vector& last_velocity_constraints() const { return gv_; }
  /// First time the relative |balance| exceeded kEnergyGrowthThreshold
  /// (reported as the energy growth onset; |dE| for a conservative model).
  std::optional<double> first_exceed_time() const { return first_exceed_; }
  static constexpr double kEnergyGrowthThreshold = 1e-3;  ///< relative |balance| of the onset

 private:
  Sample measure(const State& s);
  const System& system_;
  VelocityProjector projector_;
  double requested_scale_;
  double scale_ = 1.0;
  double E0_ = 0.0, E0p_ = 0.0;
  SeriesStats energy_, energy_projected_, position_, velocity_, balance_;
  Vector g_, gv_;
  EnergyAccount account0_;  // the scheme's account at start()
  EnergyAccount work_;      // since start()
  StepWorkMeter meter_;     // the estimate without the scheme's account
  State last_;              // the last observed state, for the estimate
  Vector dq_;
  std::optional<double> first_exceed_;
};

}  // namespace hamilton
