#include "ida_scheme.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <stdexcept>
#include <vector>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/system_evaluator.hpp"
#include "sundials_sparse.hpp"
#include "sundials_support.hpp"

namespace hamilton {

namespace {

using ConstMap = Eigen::Map<const Vector>;
using Map = Eigen::Map<Vector>;

}  // namespace

// F(t, Y, Y') for Y = (q, v, Lambda[, Mu]) (ida_scheme.hpp), and its Newton
// matrix dF/dY + c_j dF/dY', both assembled component by component
// (sparse_derivatives.hpp): O(n) per evaluation on a chain.
class IdaScheme::Residual {
 public:
  Residual(const System& system, IdaOptions::Form form)
      : system_(system),
        evaluator_(system),
        derivatives_(system),
        n_(system.coordinate_count()),
        m_(system.constraint_count()),
        ggl_(form == IdaOptions::Form::Ggl),
        f_(n_),
        jacobian_(size(), size()) {}

  int size() const { return 2 * n_ + (ggl_ ? 2 * m_ : m_); }
  int coordinates() const { return n_; }
  int constraints() const { return m_; }
  bool ggl() const { return ggl_; }
  void set_dropped(std::vector<int> rows) {
    dropped_ = std::move(rows);
    derivatives_.set_skipped_rows(dropped_);
    jacobian_ = SparseAssembly(size(), size());
  }
  std::size_t dropped() const { return dropped_.size(); }

  // 0 on success, 1 when the values are not finite (IDA retries a smaller step).
  int evaluate(double t, const double* y, const double* yp, double* r) {
    const ConstMap Y(y, size()), Yp(yp, size());
    Map R(r, size());
    const auto q = Y.head(n_), v = Y.segment(n_, n_);
    const auto lambda = Yp.segment(2 * n_, m_);
    evaluator_.applied_force(q, v, t, f_);
    R.head(n_) = Yp.head(n_) - v;
    if (ggl_) derivatives_.transpose_times(q, t, Yp.tail(m_), R.head(n_));
    auto momentum = R.segment(n_, n_);
    for (const auto& body : system_.bodies()) {
      const int o = body->offset(), k = body->coordinate_count();
      momentum.segment(o, k).noalias() = body->mass_matrix() * Yp.segment(n_ + o, k);
    }
    momentum -= f_;
    derivatives_.transpose_times(q, t, lambda, momentum);
    derivatives_.velocity_rows(q, v, t, R.segment(2 * n_, m_));
    if (ggl_) evaluator_.constraints(q, t, R.tail(m_));
    // A dependent row's multipliers are zero.
    for (const int k : dropped_) {
      R[2 * n_ + k] = Y[2 * n_ + k];
      if (ggl_) R[2 * n_ + m_ + k] = Y[2 * n_ + m_ + k];
    }
    return R.allFinite() ? 0 : 1;
  }

  // dF/dY + c_j dF/dY' at (t, Y, Y'), into jacobian() (its pattern is fixed
  // by the first call).
  void newton_matrix(double t, double cj, const double* y, const double* yp) {
    const ConstMap Y(y, size()), Yp(yp, size());
    const auto q = Y.head(n_), v = Y.segment(n_, n_);
    const auto lambda = Yp.segment(2 * n_, m_);
    SparseAssembly& J = jacobian_;
    const int mu_col = 2 * n_ + m_;
    J.begin();
    // R1 = q' - v [+ G^T mu'].
    for (int i = 0; i < n_; ++i) {
      J.add(i, i, cj);
      J.add(i, n_ + i, -1.0);
    }
    if (ggl_) {
      derivatives_.transpose_product_derivative(q, t, Yp.tail(m_), J, 0, 0, 1.0);
      derivatives_.jacobian(q, t, true, J, 0, mu_col, cj);
    }
    // R2 = M v' - f + G^T lambda.
    derivatives_.mass(J, n_, n_, cj);
    derivatives_.applied_force(q, v, t, J, n_, 0, -1.0, n_, -1.0);
    derivatives_.transpose_product_derivative(q, t, lambda, J, n_, 0, 1.0);
    derivatives_.jacobian(q, t, true, J, n_, 2 * n_, cj);
    // R3 = G v + g_t [, R4 = g].
    derivatives_.velocity_rows_derivative(q, v, t, J, 2 * n_, 0, 1.0);
    derivatives_.jacobian(q, t, false, J, 2 * n_, n_, 1.0);
    if (ggl_) derivatives_.jacobian(q, t, false, J, mu_col, 0, 1.0);
    for (const int k : dropped_) {
      J.add(2 * n_ + k, 2 * n_ + k, 1.0);
      if (ggl_) J.add(mu_col + k, mu_col + k, 1.0);
    }
    J.finish();
  }
  const SparseAssembly& jacobian() const { return jacobian_; }

 private:
  const System& system_;
  SystemEvaluator evaluator_;
  ComponentDerivatives derivatives_;
  int n_, m_;
  bool ggl_;
  Vector f_;
  std::vector<int> dropped_;
  SparseAssembly jacobian_;
};

// Owns the SUNDIALS objects; they all hang off one context per scheme, so
// schemes in different threads share nothing.
class IdaScheme::Integrator {
 public:
  Integrator(Residual& residual, const IdaOptions& options)
      : residual_(residual), options_(options) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    const int size = residual.size();
    y_ = N_VNew_Serial(size, context_);
    yp_ = y_ ? N_VNew_Serial(size, context_) : nullptr;
    id_ = yp_ ? N_VNew_Serial(size, context_) : nullptr;
    if (!id_) throw std::runtime_error("IDA: cannot allocate vectors");
    // q and v are differential; the integrated multipliers stay out of the error test.
    Map id(N_VGetArrayPointer(id_), size);
    id.setZero();
    id.head(2 * residual.coordinates()).setOnes();
  }

  ~Integrator() {
    release_solver();
    for (N_Vector v : {id_, yp_, y_})
      if (v) N_VDestroy(v);
    SUNContext_Free(&context_);
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Y = (q, v, 0[, 0]), Y' = (v, a, lambda[, 0]) from the index-1 system.
  void start(const State& s0, const Vector& a, const Vector& lambda) {
    const int n = residual_.coordinates();
    Map Y(N_VGetArrayPointer(y_), residual_.size()), Yp(N_VGetArrayPointer(yp_), residual_.size());
    Y.setZero();
    Y.head(n) = s0.q;
    Y.segment(n, n) = s0.v;
    Yp.setZero();
    Yp.head(n) = s0.v;
    Yp.segment(n, n) = a;
    Yp.segment(2 * n, residual_.constraints()) = lambda;
    // The Newton matrix's pattern (it may change with the rows left out)
    // fixes the KLU solver's: a new start makes a new solver.
    release_solver();
    residual_.newton_matrix(s0.t, 1.0, N_VGetArrayPointer(y_), N_VGetArrayPointer(yp_));
    matrix_ = make_sparse_matrix(residual_.jacobian(), context_);
    linear_solver_ = SUNLinSol_KLU(y_, matrix_, context_);
    if (!linear_solver_) throw std::runtime_error("IDA: cannot create the KLU solver");
    memory_ = IDACreate(context_);
    if (!memory_) throw std::runtime_error("IDA: IDACreate failed");
    check(IDAInit(memory_, &Integrator::residual, s0.t, y_, yp_), "IDAInit");
    check(IDASetUserData(memory_, this), "IDASetUserData");
    check(IDASetErrHandlerFn(memory_, &SundialsMessages::handler, &messages_),
          "IDASetErrHandlerFn");
    check(IDASStolerances(memory_, options_.rtol, options_.atol), "IDASStolerances");
    check(IDASetMaxNumSteps(memory_, options_.max_steps), "IDASetMaxNumSteps");
    check(IDASetId(memory_, id_), "IDASetId");
    check(IDASetSuppressAlg(memory_, SUNTRUE), "IDASetSuppressAlg");
    check(IDASetLinearSolver(memory_, linear_solver_, matrix_), "IDASetLinearSolver");
    check(IDASetJacFn(memory_, &Integrator::jacobian), "IDASetJacFn");
  }

  bool started() const { return memory_ != nullptr; }
  const double* y() const { return N_VGetArrayPointer(y_); }
  const double* yp() const { return N_VGetArrayPointer(yp_); }

  // IDASolve's flag; on a negative flag, failure() describes it.
  int integrate_to(double tout, double& tret) {
    messages_.clear();
    return IDASolve(memory_, tout, &tret, y_, yp_, IDA_NORMAL);
  }

  std::string failure(int flag, double t) const {
    return messages_.failure("IDA", IDAGetReturnFlagName(flag), t);
  }

  long steps() const { return sundials_counter(memory_, &IDAGetNumSteps); }
  long nonlinear_iterations() const { return sundials_counter(memory_, &IDAGetNumNonlinSolvIters); }

 private:
  static int residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* user_data) {
    auto* self = static_cast<Integrator*>(user_data);
    return guarded_callback(self->messages_, "residual", [&] {
      return self->residual_.evaluate(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                      N_VGetArrayPointer(r));
    });
  }

  static int jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J,
                      void* user_data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Integrator*>(user_data);
    return guarded_callback(self->messages_, "Newton matrix", [&] {
      self->residual_.newton_matrix(t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp));
      copy_to_sparse_matrix(self->residual_.jacobian(), J);
      return 0;
    });
  }

  void release_solver() {
    IDAFree(&memory_);
    memory_ = nullptr;
    if (linear_solver_) SUNLinSolFree(linear_solver_);
    if (matrix_) SUNMatDestroy(matrix_);
    linear_solver_ = nullptr;
    matrix_ = nullptr;
  }

  static void check(int flag, const char* call) { check_sundials_flag("IDA", flag, call); }

  Residual& residual_;
  IdaOptions options_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr, yp_ = nullptr, id_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  void* memory_ = nullptr;
  SundialsMessages messages_{IDA_WARNING};
};

IdaScheme::IdaScheme(const System& system, IdaOptions options)
    : system_(system), options_(options) {
  if (!system.finalized()) throw ModelError("IDA: the system must be finalized first");
  if (!(options.rtol > 0.0) || !(options.atol >= 0.0) || options.max_steps <= 0)
    throw ModelError("IDA: need rtol > 0, atol >= 0 and max_steps > 0 (got rtol " +
                     format_number(options.rtol) + ", atol " + format_number(options.atol) +
                     ", max_steps " + std::to_string(options.max_steps) + ")");
  residual_ = std::make_unique<Residual>(system, options.form);
  integrator_ = std::make_unique<Integrator>(*residual_, options_);
}

IdaScheme::~IdaScheme() = default;

std::string IdaScheme::description() const {
  const std::string form = residual_->ggl()
                               ? "IDA GGL stabilised index-2 DAE (position and velocity constraints"
                               : "IDA index-2 DAE (velocity constraint";
  const std::size_t dropped = residual_->dropped();
  return form + ", integrated multipliers out of the error test), rtol " +
         format_number(options_.rtol) + ", atol " + format_number(options_.atol) +
         (dropped ? ", " + std::to_string(dropped) + " redundant rows dropped" : "");
}

std::size_t IdaScheme::dropped_rows() const { return residual_->dropped(); }

void IdaScheme::initialize(const State& s0) {
  const int n = system_.coordinate_count();
  const int m = system_.constraint_count();
  if (s0.q.size() != n || s0.v.size() != n)
    throw ModelError("IDA: the initial state has " + std::to_string(s0.q.size()) +
                     " coordinates and " + std::to_string(s0.v.size()) + " rates; the system has " +
                     std::to_string(n));
  // IDA's Newton matrix contains [M G^T; G 0]: dependent rows would make it
  // singular, so they are left out as the endpoint scheme and CVODE do.
  const RedundancyReport redundancy = find_redundant_rows(system_, s0);
  log_dropped_rows("ida", redundancy, m);
  require_regular_saddle_point("IDA", system_, s0, redundancy.dependent_rows);
  residual_->set_dropped(redundancy.dependent_rows);
  Vector a, lambda;
  index1_accelerations(system_, s0, a, lambda);  // leaves the same rows out
  integrator_->start(s0, a, lambda);
  state_.t = s0.t;
  state_.q = s0.q;
  state_.v = s0.v;
  state_.lambda = lambda;
}

StepReport IdaScheme::advance(double h) {
  if (!integrator_->started()) throw std::logic_error("IdaScheme::advance before initialize");
  const long iterations_before = integrator_->nonlinear_iterations();
  double t_reached = state_.t;
  const int flag = integrator_->integrate_to(state_.t + h, t_reached);
  StepReport report;
  report.newton_iterations = int(integrator_->nonlinear_iterations() - iterations_before);
  if (flag < 0) {
    report.status = StepStatus::SolverError;
    report.reason = integrator_->failure(flag, t_reached);
    return report;
  }
  const int n = system_.coordinate_count();
  const ConstMap Y(integrator_->y(), residual_->size()), Yp(integrator_->yp(), residual_->size());
  state_.q = Y.head(n);
  state_.v = Y.segment(n, n);
  state_.lambda = Yp.segment(2 * n, system_.constraint_count());
  state_.t = t_reached;
  return report;
}

long IdaScheme::internal_steps() const { return integrator_->steps(); }

}  // namespace hamilton
