#pragma once
// Holonomic constraint rows g(q, t) = 0: what every joint provides.
//
// Conventions (q is the element's local coordinate vector, G = dg/dq):
// - jacobian():            G(q, t), rows() x local_size().
// - hessian_contract():    sum_r mu_r d2g_r/dq2 (local_size() square).
// - discrete_gradient():   Gd(q1, q2) with Gd (q2 - q1) = g(q2) - g(q1) exactly.
//   For constraints at most quadratic in q, G at the midpoint is exact; that is
//   the default. Non-quadratic constraints override both discrete-gradient
//   functions.
// - time_derivative():     dg/dt at fixed q (prescribed motion); zero by default.
// - acceleration_bias():   the part of d2g/dt2 that does not involve the
//   acceleration, v^T (d2g/dq2) v + 2 (dG/dt) v + d2g/dt2, so that
//   G a = -acceleration_bias() along a motion that keeps g = 0.

#include <string>

#include "hamilton/element.hpp"
#include "hamilton/energy_account.hpp"
#include "hamilton/particle_on_surface.hpp"

namespace hamilton {

/// A joint's (or a body's internal) holonomic constraint rows g(q, t) = 0.
class Constraint : public Element {
 public:
  using Element::Element;

  /// Number of rows of g.
  virtual int rows() const = 0;
  /// Name of row r in messages and CSV headers ("x", "axis_1"); "row r" by default.
  virtual std::string row_label(int r) const;

  /// g(q, t), rows() values in the rows' own units (m for point rows, 1 for
  /// direction rows); q local (m, directors 1), t in s.
  virtual void evaluate(const VectorView& q, double t, VectorOut g) const = 0;
  /// G = dg/dq(q, t), rows() x local_size().
  virtual void jacobian(const VectorView& q, double t, MatrixOut G) const = 0;
  /// H = sum_r mu_r d2g_r/dq2 (local_size() square); mu one weight per row.
  virtual void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                                MatrixOut H) const = 0;

  /// Size of row r's terms that do not depend on q (its constants, as
  /// |a(0) . b(0)| + L^2 for a distance row), in the row's units: the step's
  /// convergence test scales a row by these and by sum_j |G_rj q_j|, which
  /// alone vanishes where the coordinates do (a bob through the world origin).
  virtual double constant_terms(int r) const {
    (void)r;
    return 0.0;
  }
  /// True when g is at most quadratic in q, so that the midpoint gradient is a
  /// discrete gradient and the defaults below are exact.
  virtual bool is_quadratic() const = 0;
  /// Gd(q1, q2), rows() x local_size(), with Gd (q2 - q1) = g(q2) - g(q1)
  /// exactly; the midpoint Jacobian by default (exact when is_quadratic()).
  virtual void discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                 MatrixOut Gd) const;
  /// d/dq2 of Gd(q1, q2)^T mu (local_size() square).
  virtual void discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                            const VectorView& mu, MatrixOut H) const;
  /// Whether add_discrete_gradient_derivative_times() is its own product,
  /// without the local_size() square (a coupler's): the reduced step's
  /// dense path asks first, as for Force::has_jacobians_times().
  virtual bool has_discrete_gradient_derivative_times() const { return false; }
  /// Y += (d/dq2 of Gd(q1, q2)^T mu) X for X of local_size() rows; by default
  /// from discrete_gradient_derivative() (allocated).
  virtual void add_discrete_gradient_derivative_times(const VectorView& q1, const VectorView& q2,
                                                      double t, const VectorView& mu,
                                                      const MatrixView& X, MatrixOut Y) const;
  /// True when hessian_contract() does not depend on q or t (every row at most
  /// quadratic with constant coefficients) and discrete_gradient_derivative()
  /// is the default, half of it: the scheme then forms each row's Hessian once
  /// and contracts only its non-zeros per iteration instead of a dense
  /// local_size() square (docs/performance.md, the chain).
  virtual bool has_constant_hessian() const { return false; }
  /// Hints this constraint's per-step data into cache (hamilton/prefetch.hpp):
  /// the step calls it for the next constraint while evaluating one. No-op
  /// by default.
  virtual void prefetch_data() const {}
  /// The capability "one body's point held on a surface" (particle_on_surface.hpp),
  /// or nullptr (the default): what the minimal-coordinate baselines look for.
  virtual const ParticleOnSurface* particle_on_surface() const { return nullptr; }

  /// dg/dt at fixed q (per s; prescribed motion), zero by default.
  virtual void time_derivative(const VectorView& q, double t, VectorOut g_t) const;
  /// v^T (d2g/dq2) v + 2 (dG/dt) v + d2g/dt2 (per s^2): G a = -bias keeps g = 0.
  virtual void acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                 VectorOut bias) const;

  /// The work its multipliers lm (one per row) do on the system over a step
  /// from q1 at t1 to q2 at t1 + h (J; docs/theory.md, energy accounts):
  /// -lm . Gd (q2 - q1) = -lm . (g(q2, tm) - g(q1, tm)) by the discrete
  /// gradient's identity at the time tm = t1 + h/2 the step evaluates Gd at.
  /// `scratch` holds 2 rows() values. Booked only when work_kind() is not None.
  virtual double step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                           const VectorView& lm, VectorOut scratch) const;
  /// How step_work() is booked: None by default, since a row without time in
  /// it does no work (g(q2) - g(q1) = 0 when it holds at both step ends);
  /// Supply for a drive (prescribed motion), Dissipation for friction rows.
  virtual WorkKind work_kind() const { return WorkKind::None; }

  /// Unilateral rows (contacts, joint limits): each row is a gap g_r(q) >= 0,
  /// held at zero with a multiplier lambda_r >= 0 only while in contact
  /// (docs/theory.md, unilateral constraints). The System keeps such
  /// constraints in a list of their own (System::unilateral_constraints()),
  /// so bilateral code never sees them. False by default.
  virtual bool is_unilateral() const { return false; }
  /// Unilateral row r: Newton's coefficient of restitution e in [0, 1].
  virtual double restitution(int) const { return 0.0; }
  /// Unilateral row r: metres per unit of the row near contact (1 for a gap
  /// in m, 1 / (2 (r_A + r_B)) for a squared-distance gap, 1 for an angle in
  /// rad), so that tolerances and speeds are judged in m and m/s.
  virtual double gap_scale(int) const { return 1.0; }
  /// Coulomb's coefficient of a frictional contact, 0 (frictionless, the
  /// default) otherwise. When > 0 the rows are [gap, t_1, t_2]: rows 1 and 2
  /// are the contact point's coordinates along two tangents of the contact
  /// (m), which the step holds (sticking) or lets slip against the friction
  /// force (sliding; hamilton/coulomb_friction.hpp).
  virtual double friction_coefficient() const { return 0.0; }
  /// A frictional contact whose contact point moves over its body (a
  /// sphere rolling on a plane): its tangential rows are no functions of q
  /// but a slip map, s = W(qm) (q2 - q1) over a step (qm the midpoint), and
  /// jacobian()'s rows 1 and 2 are the velocity map W(q) (docs/theory.md,
  /// rolling). False by default: the slip is g_t(q2) - g_t(q1).
  virtual bool rolls() const { return false; }
  /// A rolling contact's slip s (2, m) over the step q1 -> q2 and its
  /// derivative dS = ds/dq2 (2 x local_size()); only called when rolls().
  virtual void rolling_slip(const VectorView& q1, const VectorView& q2, VectorOut s,
                            MatrixOut dS) const;
};

}  // namespace hamilton
