#include "hamilton/hamilton_scheme.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "newton_step_report.hpp"
#include "saddle_point_system.hpp"
#include "step_assembler.hpp"

namespace hamilton {

HamiltonScheme::HamiltonScheme(const System& system, HamiltonOptions options)
    : system_(system), options_(options) {
  if (!system.finalized()) throw std::logic_error("HamiltonScheme: System not finalized");
}

HamiltonScheme::~HamiltonScheme() = default;

std::string_view HamiltonScheme::name() const {
  return options_.placement == ConstraintPlacement::EndPoint ? "endpoint" : "midpoint";
}

std::string HamiltonScheme::description() const {
  std::string d = std::string("Hamilton's law direct solution, constraints at step ") +
                  (options_.placement == ConstraintPlacement::EndPoint ? "ends" : "midpoints");
  if (J_) d += std::string(", ") + to_string(J_->storage());
  if (!redundancy_.dependent_rows.empty())
    d += ", " + std::to_string(redundancy_.dependent_rows.size()) + " redundant rows dropped";
  return d;
}

Storage HamiltonScheme::storage() const {
  if (!J_) throw std::logic_error("HamiltonScheme::storage(): call initialize() first");
  return J_->storage();
}

long HamiltonScheme::newton_matrix_entries() const {
  if (!J_)
    throw std::logic_error("HamiltonScheme::newton_matrix_entries(): call initialize() first");
  return J_->stored_entries();
}

void HamiltonScheme::initialize(const State& s0) {
  const int m = system_.constraint_count();
  // Dependent rows are found at the initial state and dropped for the run
  // (valid while the rank does not change); the pattern is built once here.
  redundancy_ =
      options_.drop_redundant_rows ? find_redundant_rows(system_, s0) : RedundancyReport{};
  std::vector<bool> active(static_cast<std::size_t>(m), true);
  for (int r : redundancy_.dependent_rows) active[static_cast<std::size_t>(r)] = false;
  log_dropped_rows(std::string(name()).c_str(), redundancy_, m);
  assembler_ = std::make_unique<StepAssembler>(system_, options_.placement, active);
  const int size = assembler_->size();
  const Storage storage = choose_storage(options_.newton.linear_solver, size, options_.dense_limit);
  J_ = std::make_unique<JacobianMatrix>(
      size, assembler_->pattern(), storage,
      storage == Storage::Block ? assembler_->blocks() : std::vector<int>{});
  J_->set_refinement(false);  // Newton iterates on the step's true residual
  assembler_->bind(*J_);
  newton_.reset_profile();
  y_ = Vector::Zero(size);
  state_ = s0;
  index1_accelerations(system_, state_, accel_, state_.lambda);
  midpoint_ = s0.t;
  before_ = {Vector::Zero(accel_.size()), Vector::Zero(state_.lambda.size()), s0.t, false};
  corrections_ = {};
  stage_ = -1;
  unilateral_lambda_ = Vector::Zero(system_.unilateral_row_count());
  account_ = {};
  meter_ = StepWorkMeter(system_);  // here: forces may be added after finalize()
  steps_ = 0;
}

void HamiltonScheme::set_stage(int stage, int stages) {
  if (!assembler_) throw std::logic_error("HamiltonScheme: call initialize() first");
  stage_ = stage;
  if (options_.stage_corrections && stage >= 0 && corrections_.stages() != stages)
    corrections_.reset(stages, assembler_->size());
}

void HamiltonScheme::set_unilateral_active(int row, bool active) {
  set_unilateral_mode(row, active ? UnilateralMode::Active : UnilateralMode::Inactive);
}

void HamiltonScheme::set_unilateral_mode(int row, UnilateralMode mode) {
  if (!assembler_) throw std::logic_error("HamiltonScheme: call initialize() first");
  assembler_->set_unilateral_mode(row, mode);
  if (mode == UnilateralMode::Inactive) unilateral_lambda_[row] = 0.0;
}

UnilateralMode HamiltonScheme::unilateral_mode(int row) const {
  if (!assembler_) throw std::logic_error("HamiltonScheme: call initialize() first");
  return assembler_->mode(row);
}

bool HamiltonScheme::unilateral_active(int row) const {
  if (!assembler_) throw std::logic_error("HamiltonScheme: call initialize() first");
  return assembler_->unilateral_active(row);
}

StepReport HamiltonScheme::advance(double h) {
  if (!assembler_) throw std::logic_error("HamiltonScheme::advance(): call initialize() first");
  const int n = system_.coordinate_count();
  const int m = system_.constraint_count();
  // Predictor: a Taylor step, dq = h v1 + (h^2/2) a, with the step's mean
  // acceleration a and multipliers extrapolated from the last two steps'
  // (step_means.hpp); the unilateral rows' multipliers as last.
  const double w = extrapolation_weight(before_, midpoint_, state_.t + 0.5 * h);
  const double hh = 0.5 * h * h;
  const double last_weight = hh * (1.0 + w), before_weight = hh * w;
  for (Index i = 0; i < n; ++i)  // plain loops here: a particle's few unknowns
    y_[i] = h * state_.v[i] + last_weight * accel_[i] - before_weight * before_.accel[i];
  for (int r = 0; r < m; ++r)
    if (const int yr = assembler_->y_row(r); yr >= 0)
      y_[yr] = hh * ((1.0 + w) * state_.lambda[r] - w * before_.lambda[r]);
  for (Index r = 0; r < unilateral_lambda_.size(); ++r)
    y_[assembler_->y_row(m + static_cast<int>(r))] = (0.5 * h * h) * unilateral_lambda_[r];
  corrections_.correct(options_.stage_corrections ? stage_ : -1, state_.t, h, y_);
  assembler_->set_step(state_.t, h, state_.q, state_.v);
  NewtonOptions newton = options_.newton;
  if (stage_ >= 0 && options_.skip_settled_polish_in_substeps) newton.skip_settled_polish = true;
  const NewtonResult nr = newton_.solve(*assembler_, *J_, y_, newton);
  StepReport report = newton_step_report(nr);
  if (!report.ok()) {
    if (nr.worst_row >= 0) {
      const int row = nr.worst_row < n ? -1 : assembler_->constraint_row(nr.worst_row);
      report.worst = nr.worst_row < n ? system_.coordinate_origin(nr.worst_row)
                     : row < m        ? system_.constraint_origin(row)
                                      : system_.unilateral_origin(row - m);
    }
    return report;
  }
  corrections_.accept(y_);
  const auto dq = y_.head(n);
  // The last step's means become the step before's (same sizes: no allocation).
  before_.accel.swap(accel_);
  before_.lambda = state_.lambda;
  before_.midpoint = midpoint_;
  before_.valid = true;
  midpoint_ = state_.t + 0.5 * h;
  for (int r = 0; r < m; ++r) {
    const int yr = assembler_->y_row(r);
    state_.lambda[r] = yr >= 0 ? (2.0 / (h * h)) * y_[yr] : 0.0;
  }
  for (Index r = 0; r < unilateral_lambda_.size(); ++r)
    unilateral_lambda_[r] = (2.0 / (h * h)) * y_[assembler_->y_row(m + static_cast<int>(r))];
  // The work of the step's non-conservative terms, from its start q1.
  if (!meter_.empty())
    meter_.add_step(state_.q, dq, state_.t, h, state_.lambda, unilateral_lambda_, account_);
  for (Index i = 0; i < n; ++i) {
    const double v2 = 2.0 * dq[i] / h - state_.v[i];
    accel_[i] = (v2 - state_.v[i]) / h;  // over the step before's (swapped out above)
    state_.v[i] = v2;
  }
  for (Index i = 0; i < n; ++i) state_.q[i] += dq[i];
  state_.t += h;
  ++steps_;
  return report;
}

void HamiltonScheme::save(Checkpoint& c) const {
  c.state = state_;
  c.accel = accel_;
  c.midpoint = midpoint_;
  c.before = before_;
  c.carried = unilateral_lambda_;
  c.account = account_;
  c.steps = steps_;
}

void HamiltonScheme::restore(const Checkpoint& c) {
  state_ = c.state;
  accel_ = c.accel;
  midpoint_ = c.midpoint;
  before_ = c.before;
  unilateral_lambda_ = c.carried;
  account_ = c.account;
  steps_ = c.steps;
}

int HamiltonScheme::unknown_count() const {
  if (!assembler_) throw std::logic_error("HamiltonScheme: call initialize() first");
  return assembler_->size();
}

void HamiltonScheme::step_equations(const State& s1, double h, const Vector& y, Vector& R,
                                    Matrix* J) {
  if (!assembler_) throw std::logic_error("HamiltonScheme::step_equations(): initialize() first");
  Vector S(y.size());
  R.resize(y.size());
  assembler_->set_step(s1.t, h, s1.q, s1.v);
  J_->set_zero();
  assembler_->evaluate(y, R, S, J ? J_.get() : nullptr);
  if (J) *J = J_->to_dense();
}

void index1_accelerations(const System& system, const State& s, Vector& a, Vector& lambda) {
  const int n = system.coordinate_count();
  const int m = system.constraint_count();
  a.resize(n);
  lambda.resize(m);
  Vector f(n), bias(m);
  system.applied_force(s.q, s.v, s.t, f);
  system.acceleration_bias(s.q, s.v, s.t, bias);
  // Redundant loop rows are left out (their multipliers zero): the matrix stays regular.
  std::vector<bool> active(static_cast<std::size_t>(m), true);
  for (int r : find_redundant_rows(system, s).dependent_rows)
    active[static_cast<std::size_t>(r)] = false;
  SaddlePointSystem kkt(system, active);
  kkt.set_configuration(s.q, s.t);
  if (kkt.factorize() != FactorStatus::Ok) {
    // Only a starting guess for the step's Newton: rest is a safe one.
    logger()->warn("the index-1 system is singular at t = {} s: starting from zero acceleration",
                   s.t);
    a.setZero();
    lambda.setZero();
    return;
  }
  kkt.solve(f, -bias, a, lambda);
}

}  // namespace hamilton
