#pragma once
// Prescribed joint motion: a driving constraint that makes a joint
// coordinate follow a function of time,
//
//   g(q, t) = theta(q) - f(t) = 0      (wrapped into (-pi, pi] for an angle),
//
// on a ScalarJointCoordinate (joints/scalar_joint_coordinate.hpp) and a
// TimeFunction (effects/time_function.hpp). It is a rheonomic row: dg/dt =
// -f'(t) at fixed q, and the acceleration bias carries -f''(t), so the
// initial-condition projection and the ODE/DAE baselines get consistent
// rates and accelerations. (Ramps and tables have kinks where f' jumps: the
// end-point scheme only needs f at step ends, the baselines see the jump.)
//
// Energy: the end-point scheme enforces g(q2, t2) = 0, and the row's
// discrete gradient is the coordinate's, with Gd . dq = dtheta = f(t2) -
// f(t1) over a step; the multiplier therefore does the work
// -lm (f(t2) - f(t1)) on the system: the actuator's work, which is what the
// energy changes by besides the other non-conservative forces. The energy
// account books it as supplied (Constraint::step_work, the row's own
// discrete-gradient identity).

#include "effects/time_function.hpp"
#include "joints/scalar_joint_coordinate.hpp"

namespace hamilton {

class PrescribedMotion final : public Constraint {
 public:
  /// Throws ModelError naming this element for a joint without such a coordinate.
  PrescribedMotion(std::string name, const Constraint& joint, TimeFunction position,
                   int coordinate = 0);

  std::string_view type() const override { return "prescribed_motion"; }
  int rows() const override { return 1; }
  std::string row_label(int) const override { return label_; }
  const TimeFunction& position() const { return f_; }

  void evaluate(const VectorView& q, double t, VectorOut g) const override;
  void jacobian(const VectorView& q, double t, MatrixOut G) const override;
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override;
  bool is_quadratic() const override { return !theta_.is_angle(); }
  void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                         MatrixOut Gd) const override;
  void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                    const VectorView& mu, MatrixOut H) const override;
  void time_derivative(const VectorView& q, double t, VectorOut g_t) const override;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                         VectorOut bias) const override;
  /// The drive's work -lm (theta(q2) - theta(q1)) is supplied (energy account).
  WorkKind work_kind() const override { return WorkKind::Supply; }

 private:
  ScalarJointCoordinate theta_;
  TimeFunction f_;
  std::string label_;
};

}  // namespace hamilton
