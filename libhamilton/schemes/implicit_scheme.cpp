#include "implicit_scheme.hpp"

#include "hamilton/errors.hpp"
#include "hamilton/graph_surface.hpp"
#include "hamilton/particle_on_surface.hpp"

namespace hamilton {

bool ImplicitScheme::applies(const System& system, std::string* why_not) {
  auto fail = [why_not](const char* why) {
    if (why_not) *why_not = why;
    return false;
  };
  if (system.bodies().size() != 1 || system.bodies().front()->type() != "particle")
    return fail("the implicit scheme needs exactly one particle");
  const ParticleOnSurface* c = single_particle_on_surface(system);
  if (!c) return fail("the implicit scheme needs exactly one point_on_surface joint");
  if (!c->graph || !c->graph->is_quadratic())
    return fail("the implicit scheme needs a quadric surface of the form z = f(x, y)");
  if (!system.forces().empty())
    return fail("the implicit scheme supports conservative effects only");
  return true;
}

// Residual and Jacobian of the two midpoint equations, unknowns (x2, p2).
class ImplicitScheme::Problem final : public NewtonProblem {
 public:
  Problem(const System& system, const SurfaceParticle& particle)
      : system_(system), particle_(particle), ql_(3), dV_(3), H_(3, 3) {}

  void set_step(const Eigen::Vector4d& z1, double h) {
    z1_ = z1;
    h_ = h;
  }

  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override {
    using Vec2 = SurfaceParticle::Vec2;
    using Mat2 = SurfaceParticle::Mat2;
    const Vec2 x1 = z1_.head<2>(), p1 = z1_.tail<2>();
    const Vec2 x2 = y.head<2>(), p2 = y.tail<2>();
    const Vec2 xm = 0.5 * (x1 + x2), pm = 0.5 * (p1 + p2);
    const Mat2 W = particle_.inverse_mass(xm);
    Mat2 Wk[2];
    for (int k = 0; k < 2; ++k) Wk[k] = particle_.inverse_mass_derivative(xm, k);
    // Reduced potential gradient and Hessian through the embedding (x, y, f).
    reduced_potential(xm);
    const Vec2 Wp = W * pm;
    Vec2 kin;
    for (int k = 0; k < 2; ++k) kin[k] = 0.5 * pm.dot(Wk[k] * pm);
    const double h = h_;
    for (int i = 0; i < 2; ++i) {
      // The terms before they cancel include x1, x2 (p1, p2) themselves:
      // their difference carries the round-off of their size.
      R[i] = x2[i] - x1[i] - h * Wp[i];
      S[i] = std::abs(x2[i]) + std::abs(x1[i]) + h * std::abs(Wp[i]);
      R[2 + i] = p2[i] - p1[i] + h * (kin[i] + dVr_[i]);
      S[2 + i] = std::abs(p2[i]) + std::abs(p1[i]) + h * (std::abs(kin[i]) + std::abs(dVr_[i]));
    }
    if (!J) return;
    // dxm/dx2 = dpm/dp2 = 1/2.
    Mat2 A;  // A(i, k) = (dW/dx_k pm)_i
    for (int k = 0; k < 2; ++k) A.col(k) = Wk[k] * pm;
    Mat2 Hxx;
    for (int k = 0; k < 2; ++k)
      for (int l = 0; l < 2; ++l)
        Hxx(k, l) =
            0.5 * pm.dot(particle_.inverse_mass_second_derivative(xm, k, l) * pm) + Hr_(k, l);
    Eigen::Matrix4d Jz;
    Jz.topLeftCorner<2, 2>() = Mat2::Identity() - 0.5 * h * A;
    Jz.topRightCorner<2, 2>() = -0.5 * h * W;
    Jz.bottomLeftCorner<2, 2>() = 0.5 * h * Hxx;
    Jz.bottomRightCorner<2, 2>() = Mat2::Identity() + 0.5 * h * A.transpose();
    double* v = J->values();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) v[J->slot(r, c)] = Jz(r, c);
  }

  void increment_floor(const Vector& y, Vector& floor) override {
    const double tiny = std::numeric_limits<double>::min();
    floor.head(2).setConstant(1e-6 * y.head(2).cwiseAbs().maxCoeff() + tiny);
    floor.tail(2).setConstant(1e-6 * y.tail(2).cwiseAbs().maxCoeff() + tiny);
  }

 private:
  void reduced_potential(const SurfaceParticle::Vec2& x) {
    const Vector3 P = particle_.position(x);
    const Eigen::Matrix<double, 3, 2> JP = particle_.embedding_jacobian(x);
    Vector3 grad = Vector3::Zero();
    Matrix3 hess = Matrix3::Zero();
    for (const auto& pot : system_.potentials()) {
      ql_ = P;  // a one-particle system: every potential acts on its 3 coordinates
      pot->gradient(ql_, dV_);
      grad += dV_;
      if (!pot->has_zero_hessian()) {
        pot->hessian(ql_, H_);
        hess += H_;
      }
    }
    dVr_ = JP.transpose() * grad;
    Hr_ = JP.transpose() * hess * JP + grad.z() * particle_.surface_hessian();
  }

  const System& system_;
  const SurfaceParticle& particle_;
  Eigen::Vector4d z1_;
  double h_ = 0.0;
  Vector ql_, dV_;
  Matrix H_;
  SurfaceParticle::Vec2 dVr_;
  SurfaceParticle::Mat2 Hr_;
};

ImplicitScheme::ImplicitScheme(const System& system, NewtonOptions newton)
    : system_(system), newton_options_(newton), newton_(4), y_(4) {
  std::string why;
  if (!applies(system, &why)) throw ModelError(why);
  const ParticleOnSurface* c = single_particle_on_surface(system);
  // Share the joint's surface without owning it: the system outlives the scheme.
  particle_ = std::make_unique<SurfaceParticle>(
      c->body->mass(), std::shared_ptr<const GraphSurface>(std::shared_ptr<void>(), c->graph));
  problem_ = std::make_unique<Problem>(system, *particle_);
  std::vector<std::pair<int, int>> all;
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) all.emplace_back(r, col);
  J_ = std::make_unique<JacobianMatrix>(4, all, Storage::Dense);
}

ImplicitScheme::~ImplicitScheme() = default;

void ImplicitScheme::initialize(const State& s0) {
  const SurfaceParticle::Vec2 x = s0.q.head<2>();
  const SurfaceParticle::Vec2 u = s0.v.head<2>();
  z_.head<2>() = x;
  z_.tail<2>() = particle_->mass_matrix(x) * u;
  state_ = s0;
  state_.lambda = Vector::Zero(system_.constraint_count());
  steps_ = 0;
  update_full_state();
}

void ImplicitScheme::update_full_state() {
  const SurfaceParticle::Vec2 x = z_.head<2>();
  const SurfaceParticle::Vec2 u = particle_->inverse_mass(x) * z_.tail<2>();
  state_.q = particle_->position(x);
  state_.v = particle_->velocity(x, u);
}

void ImplicitScheme::step_equations(const Eigen::Vector4d& z1, double h, const Vector& y, Vector& R,
                                    Matrix* J) {
  Vector S(4);
  R.resize(4);
  problem_->set_step(z1, h);
  J_->set_zero();
  problem_->evaluate(y, R, S, J ? J_.get() : nullptr);
  if (J) *J = J_->to_dense();
}

StepReport ImplicitScheme::advance(double h) {
  problem_->set_step(z_, h);
  // Predictor: an explicit Euler step of Hamilton's equations is implied by
  // the last state; the previous state itself is a robust start at small h.
  y_ = z_;
  const NewtonResult nr = newton_.solve(*problem_, *J_, y_, newton_options_);
  StepReport report;
  report.newton_iterations = nr.iterations;
  if (nr.status != NewtonStatus::Converged) {
    report.status = nr.status == NewtonStatus::Singular    ? StepStatus::Singular
                    : nr.status == NewtonStatus::Diverged  ? StepStatus::Diverged
                    : nr.status == NewtonStatus::NonFinite ? StepStatus::NonFinite
                                                           : StepStatus::NotConverged;
    report.reason = to_string(nr.status);
    report.worst_residual = nr.residual;
    const char* eq[] = {"x kinematics", "y kinematics", "p_x balance", "p_y balance"};
    if (nr.worst_row >= 0) report.worst = {system_.bodies().front()->name(), eq[nr.worst_row]};
    return report;
  }
  z_ = y_;
  state_.t += h;
  ++steps_;
  update_full_state();
  return report;
}

}  // namespace hamilton
