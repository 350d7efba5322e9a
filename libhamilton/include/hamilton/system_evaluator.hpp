#pragma once
// Whole-system evaluations that allocate nothing per call: one set of local
// buffers per element, gathered and scattered through the element's dofs.
// (System's own whole-system functions gather through temporaries; the
// integrators' right-hand sides call these instead.) Not thread-safe: one
// evaluator per integrator.

#include <vector>

#include "hamilton/system.hpp"

namespace hamilton {

class SystemEvaluator {
 public:
  explicit SystemEvaluator(const System& system) : system_(system) {
    for (const auto& p : system.potentials()) potentials_.emplace_back(p->local_size(), 0);
    for (const auto& f : system.forces()) forces_.emplace_back(f->local_size(), 0);
    for (const auto& c : system.constraints())
      constraints_.emplace_back(c->local_size(), c->rows());
  }

  /// f = -dV/dq + Q(q, v, t).
  void applied_force(const VectorView& q, const VectorView& v, double t, VectorOut f) {
    f.setZero();
    for (std::size_t i = 0; i < potentials_.size(); ++i) {
      const Potential& p = *system_.potentials()[i];
      Local& b = potentials_[i];
      gather(p, q, b.q);
      p.gradient(b.q, b.out);
      for (int k = 0; k < p.local_size(); ++k) f[p.dofs()[std::size_t(k)]] -= b.out[k];
    }
    for (std::size_t i = 0; i < forces_.size(); ++i) {
      const Force& fo = *system_.forces()[i];
      Local& b = forces_[i];
      gather(fo, q, b.q);
      gather(fo, v, b.v);
      fo.evaluate(b.q, b.v, t, b.out);
      for (int k = 0; k < fo.local_size(); ++k) f[fo.dofs()[std::size_t(k)]] += b.out[k];
    }
  }

  /// g(q, t), m values.
  void constraints(const VectorView& q, double t, VectorOut g) {
    each_constraint(q, nullptr, [&](const Constraint& con, Local& b, int r0) {
      con.evaluate(b.q, t, g.segment(r0, con.rows()));
    });
  }

  void constraint_jacobian(const VectorView& q, double t, MatrixOut G) {
    G.setZero();
    each_constraint(q, nullptr, [&](const Constraint& con, Local& b, int r0) {
      con.jacobian(b.q, t, b.jac);
      for (int k = 0; k < con.local_size(); ++k)
        G.col(con.dofs()[std::size_t(k)]).segment(r0, con.rows()) += b.jac.col(k);
    });
  }

  /// The part of d2g/dt2 without the acceleration (constraint.hpp).
  void acceleration_bias(const VectorView& q, const VectorView& v, double t, VectorOut bias) {
    each_constraint(q, &v, [&](const Constraint& con, Local& b, int r0) {
      con.acceleration_bias(b.q, b.v, t, bias.segment(r0, con.rows()));
    });
  }

  /// dg/dt at fixed q (prescribed motion).
  void constraint_time_derivative(const VectorView& q, double t, VectorOut g_t) {
    each_constraint(q, nullptr, [&](const Constraint& con, Local& b, int r0) {
      con.time_derivative(b.q, t, g_t.segment(r0, con.rows()));
    });
  }

 private:
  struct Local {
    Local(int size, int rows) : q(size), v(size), out(size), jac(rows, size) {}
    Vector q, v, out;
    Matrix jac;
  };
  /// Calls f(constraint, its buffers, its first row) for every constraint,
  /// its coordinates gathered into the buffers' q (and v when given).
  template <class F>
  void each_constraint(const VectorView& q, const VectorView* v, F&& f) {
    for (std::size_t c = 0; c < constraints_.size(); ++c) {
      const Constraint& con = *system_.constraints()[c];
      Local& b = constraints_[c];
      gather(con, q, b.q);
      if (v) gather(con, *v, b.v);
      f(con, b, system_.row_offset(c));
    }
  }
  const System& system_;
  std::vector<Local> potentials_, forces_, constraints_;
};

}  // namespace hamilton
