#pragma once
// The paper's "implicit" direct solution (its Eqs. 26-29, generalised to a
// particle on a quadric graph surface z = f(x, y)): Hamilton's law in
// minimal coordinates x = (x, y) and momenta p = M(x) u, with constant shape
// functions in the step, which is the implicit midpoint rule on Hamilton's
// equations of H(x, p) = 1/2 p^T W(x) p + V(x, y, f(x, y)):
//
//   x2 - x1 - h W(xm) pm                                   = 0
//   p2 - p1 + h [1/2 pm^T dW/dx_k(xm) pm + dV/dx_k(xm)]_k   = 0
//
// xm, pm the step midpoints. The constraint holds exactly by construction;
// the energy error is O(h^2) and periodic (symplectic, not energy-exact).

#include <memory>

#include "bodies/surface_particle.hpp"
#include "hamilton/jacobian_matrix.hpp"
#include "hamilton/newton.hpp"
#include "hamilton/scheme.hpp"

namespace hamilton {

class ImplicitScheme final : public Scheme {
 public:
  // Throws ModelError when the system is not one particle on a quadric graph
  // surface with potentials only (why_not() says what is missing).
  ImplicitScheme(const System& system, NewtonOptions newton);
  ~ImplicitScheme() override;
  static bool applies(const System& system, std::string* why_not);

  std::string_view name() const override { return "implicit"; }
  std::string description() const override {
    return "Hamilton's law in minimal coordinates (implicit midpoint in x, p)";
  }
  void initialize(const State& s0) override;
  StepReport advance(double h) override;
  const State& state() const override { return state_; }
  long internal_steps() const override { return steps_; }

  // Residual (and dense Jacobian) of the step from z1 = (x, y, p_x, p_y) at
  // y = (x2, p2): for tests.
  void step_equations(const Eigen::Vector4d& z1, double h, const Vector& y, Vector& R, Matrix* J);

 private:
  class Problem;
  void update_full_state();
  const System& system_;
  NewtonOptions newton_options_;
  std::unique_ptr<SurfaceParticle> particle_;
  std::unique_ptr<Problem> problem_;
  std::unique_ptr<JacobianMatrix> J_;
  NewtonSolver newton_;
  Eigen::Vector4d z_;  // (x, y, p_x, p_y)
  Vector y_;
  State state_;
  long steps_ = 0;
};

}  // namespace hamilton
