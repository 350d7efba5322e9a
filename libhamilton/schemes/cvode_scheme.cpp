#include "cvode_scheme.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/LU>
#include <stdexcept>

#include "hamilton/errors.hpp"
#include "hamilton/graph_surface.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/particle_on_surface.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/system_evaluator.hpp"
#include "sundials_support.hpp"

namespace hamilton {

namespace {

using ConstMap = Eigen::Map<const Vector>;
using Map = Eigen::Map<Vector>;
using Vec2 = Eigen::Vector2d;

}  // namespace

// One ODE form: its unknowns y, their rates, and the map back to the full state.
class CvodeScheme::Ode {
 public:
  virtual ~Ode() = default;
  virtual int size() const = 0;
  virtual void pack(const State& s, double* y) const = 0;
  // 0 on success, 1 when the values are not finite (CVODE retries a smaller step).
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  // Full q, v and lambda at time t.
  virtual void unpack(double t, const double* y, State& s) = 0;
  virtual void check_initial_state(const State&) {}
  virtual std::size_t dropped_rows() const { return 0; }
};

// Paper Eqs. 4-7: (x, y, u, v) of one particle on a graph surface z = f(x, y).
class CvodeScheme::MinimalOde final : public CvodeScheme::Ode {
 public:
  MinimalOde(const System& system, const GraphSurface& surface)
      : surface_(surface), evaluator_(system), mass_(system.bodies().front()->mass()), G_(1, 3) {}

  int size() const override { return 4; }

  void pack(const State& s, double* y) const override {
    y[0] = s.q[0];
    y[1] = s.q[1];
    y[2] = s.v[0];
    y[3] = s.v[1];
  }

  int rhs(double t, const double* y, double* ydot) override {
    const Vec2 u(y[2], y[3]);
    const Vec2 a = acceleration(t, Vec2(y[0], y[1]), u);
    ydot[0] = u[0];
    ydot[1] = u[1];
    ydot[2] = a[0];
    ydot[3] = a[1];
    return a.allFinite() ? 0 : 1;
  }

  void unpack(double t, const double* y, State& s) override {
    const Vec2 u(y[2], y[3]);
    const Vec2 a = acceleration(t, Vec2(y[0], y[1]), u);
    s.q = q_;
    s.v = v_;
    // Multiplier of the Cartesian system m a_cart = f - G^T lambda: G^T lambda
    // is the part of f - m a_cart normal to the surface (the rest is zero).
    const Vector3 a_cart(a[0], a[1], graph_.grad.dot(a) + u.dot(graph_.hess * u));
    const Vector3 normal_force = f_ - mass_ * a_cart;
    evaluator_.constraint_jacobian(s.q, t, G_);
    s.lambda.resize(1);
    s.lambda[0] = G_.row(0).dot(normal_force) / G_.row(0).squaredNorm();
  }

 private:
  // Solves m [(I + n n^T) a + n (u^T H u)] = F_xy + F_z n; also leaves the
  // full q, v and applied force F at (x, u) in the members.
  Vec2 acceleration(double t, const Vec2& x, const Vec2& u) {
    graph_ = surface_.graph(x[0], x[1]);
    const Vec2& n = graph_.grad;
    q_ << x[0], x[1], graph_.f;
    v_ << u[0], u[1], n.dot(u);
    evaluator_.applied_force(q_, v_, t, f_);
    const Vec2 r = (f_.head<2>() + f_[2] * n) / mass_ - n * u.dot(graph_.hess * u);
    // (I + n n^T)^-1 = I - n n^T / (1 + n.n) (Sherman-Morrison).
    return r - n * (n.dot(r) / (1.0 + n.squaredNorm()));
  }

  const GraphSurface& surface_;
  SystemEvaluator evaluator_;
  double mass_;
  GraphSurface::Graph graph_;
  Vector q_ = Vector::Zero(3), v_ = Vector::Zero(3), f_ = Vector::Zero(3);
  Matrix G_;
};

// y = (q, v); a from [M G^T; G 0] [a; lambda] = [f; -bias].
class CvodeScheme::Index1Ode final : public CvodeScheme::Ode {
 public:
  explicit Index1Ode(const System& system)
      : system_(system),
        evaluator_(system),
        n_(system.coordinate_count()),
        m_(system.constraint_count()),
        K_(Matrix::Zero(n_ + m_, n_ + m_)),
        G_(m_, n_),
        rhs_(n_ + m_),
        solution_(n_ + m_),
        lu_(n_ + m_) {
    K_.topLeftCorner(n_, n_) = system.mass_matrix();
  }

  int size() const override { return 2 * n_; }

  void pack(const State& s, double* y) const override {
    Map yv(y, 2 * n_);
    yv << s.q, s.v;
  }

  int rhs(double t, const double* y, double* ydot) override {
    const ConstMap yv(y, 2 * n_);
    Map rates(ydot, 2 * n_);
    solve(t, yv.head(n_), yv.tail(n_));
    rates.head(n_) = yv.tail(n_);
    rates.tail(n_) = solution_.head(n_);
    return solution_.allFinite() ? 0 : 1;
  }

  void unpack(double t, const double* y, State& s) override {
    const ConstMap yv(y, 2 * n_);
    s.q = yv.head(n_);
    s.v = yv.tail(n_);
    solve(t, s.q, s.v);
    s.lambda = solution_.tail(m_);
  }

  // Partial pivoting keeps the right-hand side free of allocations but needs
  // a nonsingular matrix. Dependent rows (a closed loop of spatial joints)
  // are found at the initial state and left out as the endpoint scheme does:
  // each becomes the row lambda_r = 0, which changes nothing else because
  // its condition is implied by the rows kept. Anything still singular is
  // refused with a clear reason.
  void check_initial_state(const State& s0) override {
    const RedundancyReport redundancy = find_redundant_rows(system_, s0);
    dropped_ = redundancy.dependent_rows;
    log_dropped_rows("cvode", redundancy, m_);
    require_regular_saddle_point("CVODE index-1 form", system_, s0, dropped_);
  }

  /// Rows left out, for description().
  std::size_t dropped_rows() const override { return dropped_.size(); }

 private:
  void solve(double t, const VectorView& q, const VectorView& v) {
    evaluator_.constraint_jacobian(q, t, G_);
    K_.bottomLeftCorner(m_, n_) = G_;
    K_.topRightCorner(n_, m_) = G_.transpose();
    evaluator_.applied_force(q, v, t, rhs_.head(n_));
    evaluator_.acceleration_bias(q, v, t, rhs_.tail(m_));
    rhs_.tail(m_) *= -1.0;
    for (const int r : dropped_) {
      K_.row(n_ + r).setZero();
      K_.col(n_ + r).setZero();
      K_(n_ + r, n_ + r) = 1.0;
      rhs_[n_ + r] = 0.0;
    }
    lu_.compute(K_);
    solution_ = lu_.solve(rhs_);
  }

  const System& system_;
  SystemEvaluator evaluator_;
  int n_, m_;
  Matrix K_, G_;
  Vector rhs_, solution_;
  Eigen::PartialPivLU<Matrix> lu_;
  std::vector<int> dropped_;  // dependent rows, left out (lambda = 0)
};

// Owns the SUNDIALS objects; they all hang off one context per scheme, so
// schemes in different threads share nothing.
class CvodeScheme::Integrator {
 public:
  Integrator(Ode& ode, const CvodeOptions& options) : ode_(ode), options_(options) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    y_ = N_VNew_Serial(ode.size(), context_);
    if (!y_) throw std::runtime_error("CVODE: cannot allocate the state vector");
    if (options.method == CvodeOptions::Method::Adams) {
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      if (!nonlinear_solver_)
        throw std::runtime_error("CVODE: cannot create the fixed-point solver");
    } else {
      matrix_ = SUNDenseMatrix(ode.size(), ode.size(), context_);
      linear_solver_ = matrix_ ? SUNLinSol_Dense(y_, matrix_, context_) : nullptr;
      if (!linear_solver_) throw std::runtime_error("CVODE: cannot create the dense linear solver");
    }
  }

  ~Integrator() {
    CVodeFree(&memory_);
    if (nonlinear_solver_) SUNNonlinSolFree(nonlinear_solver_);
    if (linear_solver_) SUNLinSolFree(linear_solver_);
    if (matrix_) SUNMatDestroy(matrix_);
    if (y_) N_VDestroy(y_);
    SUNContext_Free(&context_);
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  void start(const State& s0) {
    ode_.pack(s0, N_VGetArrayPointer(y_));
    if (memory_) {
      check(CVodeReInit(memory_, s0.t, y_), "CVodeReInit");
      return;
    }
    const int lmm = options_.method == CvodeOptions::Method::Adams ? CV_ADAMS : CV_BDF;
    memory_ = CVodeCreate(lmm, context_);
    if (!memory_) throw std::runtime_error("CVODE: CVodeCreate failed");
    check(CVodeInit(memory_, &Integrator::rhs, s0.t, y_), "CVodeInit");
    check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(memory_, &SundialsMessages::handler, &messages_),
          "CVodeSetErrHandlerFn");
    check(CVodeSStolerances(memory_, options_.rtol, options_.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(memory_, options_.max_steps), "CVodeSetMaxNumSteps");
    if (nonlinear_solver_)
      check(CVodeSetNonlinearSolver(memory_, nonlinear_solver_), "CVodeSetNonlinearSolver");
    else
      check(CVodeSetLinearSolver(memory_, linear_solver_, matrix_), "CVodeSetLinearSolver");
  }

  bool started() const { return memory_ != nullptr; }
  const double* y() const { return N_VGetArrayPointer(y_); }

  // CVode's flag; on a negative flag, failure() describes it.
  int integrate_to(double tout, double& tret) {
    messages_.clear();
    return CVode(memory_, tout, y_, &tret, CV_NORMAL);
  }

  std::string failure(int flag, double t) const {
    return messages_.failure("CVODE", CVodeGetReturnFlagName(flag), t);
  }

  long steps() const { return sundials_counter(memory_, &CVodeGetNumSteps); }
  long nonlinear_iterations() const {
    return sundials_counter(memory_, &CVodeGetNumNonlinSolvIters);
  }

 private:
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Integrator*>(user_data);
    return guarded_callback(self->messages_, "right-hand side", [&] {
      return self->ode_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    });
  }

  static void check(int flag, const char* call) { check_sundials_flag("CVODE", flag, call); }

  Ode& ode_;
  CvodeOptions options_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  SUNNonlinearSolver nonlinear_solver_ = nullptr;
  void* memory_ = nullptr;
  SundialsMessages messages_{CV_WARNING};
};

bool CvodeScheme::minimal_form_applies(const System& system, std::string* why_not) {
  auto fail = [why_not](const char* why) {
    if (why_not) *why_not = why;
    return false;
  };
  if (system.bodies().size() != 1) return fail("the minimal form needs exactly one body");
  const Body& body = *system.bodies().front();
  const double m = body.mass();
  if (body.coordinate_count() != 3 || body.has_extent() ||
      !body.point_map(Vector3::Zero()).isIdentity(0.0) ||
      !body.mass_matrix().isApprox(m * Matrix::Identity(3, 3), 0.0))
    return fail("the minimal form needs a particle (Cartesian x, y, z and mass matrix m I)");
  const ParticleOnSurface* joint = single_particle_on_surface(system);
  if (!joint) return fail("the minimal form needs exactly one point_on_surface joint");
  if (!joint->graph) return fail("the minimal form needs a surface of the form z = f(x, y)");
  if (!system.forces().empty())
    return fail("the minimal form supports potentials only (the paper's conservative ODE)");
  return true;
}

CvodeScheme::CvodeScheme(const System& system, CvodeOptions options)
    : system_(system), options_(options) {
  if (!system.finalized()) throw ModelError("CVODE: the system must be finalized first");
  if (!(options.rtol > 0.0) || !(options.atol >= 0.0) || options.max_steps <= 0)
    throw ModelError("CVODE: need rtol > 0, atol >= 0 and max_steps > 0 (got rtol " +
                     format_number(options.rtol) + ", atol " + format_number(options.atol) +
                     ", max_steps " + std::to_string(options.max_steps) + ")");
  std::string why_not;
  const bool minimal = minimal_form_applies(system, &why_not);
  if (options.form == CvodeOptions::Form::Minimal && !minimal)
    throw ModelError("CVODE: " + why_not);
  if (options.form == CvodeOptions::Form::Auto)
    options_.form = minimal ? CvodeOptions::Form::Minimal : CvodeOptions::Form::Index1;
  if (options_.form == CvodeOptions::Form::Minimal)
    ode_ = std::make_unique<MinimalOde>(system, *single_particle_on_surface(system)->graph);
  else
    ode_ = std::make_unique<Index1Ode>(system);
  integrator_ = std::make_unique<Integrator>(*ode_, options_);
}

CvodeScheme::~CvodeScheme() = default;

std::string CvodeScheme::description() const {
  const bool adams = options_.method == CvodeOptions::Method::Adams;
  const bool minimal = options_.form == CvodeOptions::Form::Minimal;
  return std::string("CVODE ") + (adams ? "Adams (fixed point)" : "BDF (Newton, dense)") + ", " +
         (minimal ? "minimal coordinates" : "index-1 ODE") + ", rtol " +
         format_number(options_.rtol) + ", atol " + format_number(options_.atol) +
         (ode_->dropped_rows()
              ? ", " + std::to_string(ode_->dropped_rows()) + " redundant rows dropped"
              : "");
}

void CvodeScheme::initialize(const State& s0) {
  const int n = system_.coordinate_count();
  if (s0.q.size() != n || s0.v.size() != n)
    throw ModelError("CVODE: the initial state has " + std::to_string(s0.q.size()) +
                     " coordinates and " + std::to_string(s0.v.size()) + " rates; the system has " +
                     std::to_string(n));
  ode_->check_initial_state(s0);
  integrator_->start(s0);
  state_.t = s0.t;
  ode_->unpack(s0.t, integrator_->y(), state_);
}

StepReport CvodeScheme::advance(double h) {
  if (!integrator_->started()) throw std::logic_error("CvodeScheme::advance before initialize");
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
  ode_->unpack(t_reached, integrator_->y(), state_);
  state_.t = t_reached;
  return report;
}

long CvodeScheme::internal_steps() const { return integrator_->steps(); }

}  // namespace hamilton
