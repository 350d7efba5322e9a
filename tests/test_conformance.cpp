// The conformance suite: one test per registered component type
// (Conformance.<type>, ctest Conformance/<type>), generated from the
// registry, so a type joins by being registered and a registered type
// without a fixture fails. For each case of the type's fixture (a small
// model file in which the component is named `tested`), at the case's
// consistent initial configuration and at random perturbations of it:
//
// - constraints (joints; a surface's point_on_surface; a body's own rows):
//   G and sum mu_r d2g_r against central differences, H symmetric, the
//   discrete-gradient identity Gd(q1, q2) (q2 - q1) = g(q2) - g(q1), Gd
//   symmetric in (q1, q2), its q2-derivative against differences, dg/dt and
//   the acceleration bias against differences along (v, 1) in (q, t), the
//   claims (quadratic: Gd is the midpoint G; constant Hessian: the same at
//   another q and t, Gd's derivative half of it), the joint coordinates'
//   count and rates, and no allocation in the per-step kernels; a rolling
//   contact's slip rows (Constraint::rolls(): no functions of q) instead:
//   their Gd the velocity map at the midpoint, the slip and its
//   q2-derivative against differences, d(W^T mu)/dq against differences;
// - potentials: dV and d2V against differences, the discrete-gradient
//   identity and symmetry, its derivative, the quadratic / zero-Hessian claims;
// - forces: dQ/dq and dQ/dv against differences;
// - bodies: a symmetric positive definite mass matrix, and their own rows as
//   constraints.

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "hamilton/logging.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/system.hpp"
#include "joints/joint_coordinates.hpp"
#include "model/component_registry.hpp"
#include "model/yaml_loader.hpp"
#include "support/counting_malloc.hpp"
#include "support/finite_differences.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

constexpr int kRandomConfigurations = 3;

// Finite-difference step and tolerance for a case: a near-singular case is
// perturbed little and differentiated on a finer scale.
struct Scales {
  double eps, tol;
};
Scales scales_of(const ConformanceCase& c) {
  return c.perturbation < 1e-2 ? Scales{1e-8, 1e-5} : Scales{1e-6, 1e-7};
}

// q0 and random perturbations of it.
std::vector<Vector> configurations(const Vector& q0, double scale, std::mt19937& rng) {
  std::vector<Vector> out = {q0};
  if (scale > 0.0)
    for (int k = 0; k < kRandomConfigurations; ++k)
      out.push_back(q0 + random_vector(rng, q0.size(), scale));
  return out;
}

double max_abs(const Matrix& a) { return a.size() ? a.cwiseAbs().maxCoeff() : 0.0; }

void check_constraint(const Constraint& con, const Vector& q0, const Vector& v0,
                      const ConformanceClaims& claims, const ConformanceCase& cc,
                      std::mt19937& rng) {
  const Index m = con.rows();
  const Index n = q0.size();
  const Scales s = scales_of(cc);
  const bool quadratic = cc.quadratic >= 0 ? cc.quadratic > 0 : claims.quadratic;
  EXPECT_EQ(con.is_quadratic(), quadratic) << "the quadratic claim";
  EXPECT_EQ(con.has_constant_hessian(), claims.constant_hessian) << "the constant-Hessian claim";
  // A rolling contact's slip rows are a velocity map, not a gradient: the
  // checks of g's derivatives take its holonomic rows (the gap) only.
  const bool rolls = con.rolls();
  const Index mh = rolls ? 1 : m;
  auto g = [&](const Vector& x, double t = 0.0) {
    Vector out(m);
    con.evaluate(x, t, out);
    return Vector(out.head(mh));
  };
  int trial = 0;
  for (const Vector& q : configurations(q0, cc.perturbation, rng)) {
    SCOPED_TRACE("configuration " + std::to_string(trial++));
    Matrix G(m, n);
    con.jacobian(q, 0.0, G);
    EXPECT_LT(relative_error(G.topRows(mh),
                             numeric_jacobian([&](const Vector& x) { return g(x); }, q, mh, s.eps)),
              s.tol)
        << "G against central differences";
    const Vector mu = random_vector(rng, m);
    Matrix H(n, n);
    con.hessian_contract(q, 0.0, mu, H);
    auto Gmu = [&](const Vector& x) {
      Matrix Gx(m, n);
      con.jacobian(x, 0.0, Gx);
      return Vector(Gx.transpose() * mu);
    };
    EXPECT_LT(relative_error(H, numeric_jacobian(Gmu, q, n, s.eps)), s.tol)
        << "sum mu_r d2g_r against differences of G^T mu";
    if (!rolls) {  // a slip map's d(W^T mu)/dq is not symmetric: W is no gradient
      EXPECT_LE(max_abs(H - H.transpose()), 1e-14 * std::max(1.0, H.norm())) << "H symmetric";
    }
    // The discrete gradient: exact identity, symmetric in (q1, q2).
    const Vector q2 = q + random_vector(rng, n, std::max(cc.perturbation, 1e-6));
    Matrix Gd(m, n), Gd21(m, n);
    con.discrete_gradient(q, q2, 0.0, Gd);
    con.discrete_gradient(q2, q, 0.0, Gd21);
    const Vector dg = g(q2) - g(q);
    EXPECT_LE(max_abs(Gd.topRows(mh) * (q2 - q) - dg), 1e-13 * (1.0 + g(q).norm() + dg.norm()))
        << "Gd (q2 - q1) = g(q2) - g(q1)";
    if (rolls) {
      // The slip rows: Gd = W(qm), s = W(qm) (q2 - q1), ds/dq2 against differences.
      Matrix Gm(m, n), dS(2, n);
      con.jacobian(0.5 * (q + q2), 0.0, Gm);
      EXPECT_LE(max_abs(Gd.bottomRows(2) - Gm.bottomRows(2)), 1e-13 * (1.0 + Gm.norm()))
          << "rolling: the slip rows' Gd is W at the midpoint";
      auto slip = [&](const Vector& x) {
        Eigen::Vector2d sv;
        Matrix unused(2, n);
        con.rolling_slip(q, x, sv, unused);
        return Vector(sv);
      };
      Eigen::Vector2d sv;
      con.rolling_slip(q, q2, sv, dS);
      EXPECT_LE(max_abs(sv - Gm.bottomRows(2) * (q2 - q)), 1e-13 * (1.0 + sv.norm()))
          << "rolling: s = W(qm) (q2 - q1)";
      EXPECT_LT(relative_error(dS, numeric_jacobian(slip, q2, 2, s.eps)), s.tol)
          << "rolling: ds/dq2 against differences";
    }
    EXPECT_LE(max_abs(Gd - Gd21), 1e-13 * (1.0 + Gd.norm())) << "Gd symmetric in (q1, q2)";
    if (quadratic) {
      Matrix Gm(m, n);
      con.jacobian(0.5 * (q + q2), 0.0, Gm);
      EXPECT_LE(max_abs(Gd - Gm), 1e-13 * (1.0 + Gm.norm()))
          << "quadratic: Gd is G at the midpoint";
    }
    Matrix Hd(n, n);
    con.discrete_gradient_derivative(q, q2, 0.0, mu, Hd);
    auto Gdmu = [&](const Vector& x) {
      Matrix Gx(m, n);
      con.discrete_gradient(q, x, 0.0, Gx);
      return Vector(Gx.transpose() * mu);
    };
    EXPECT_LT(relative_error(Hd, numeric_jacobian(Gdmu, q2, n, s.eps)), 10 * s.tol)
        << "the discrete gradient's q2-derivative against differences";
    if (con.has_discrete_gradient_derivative_times()) {
      // Its own product with a tangent: the matrix's, and differences of
      // Gd^T mu along each column.
      Matrix X(n, 5);
      for (int j = 0; j < 5; ++j) X.col(j) = random_vector(rng, n);
      Matrix Y = Matrix::Ones(n, 5);
      con.add_discrete_gradient_derivative_times(q, q2, 0.0, mu, X, Y);
      const Matrix expected = Matrix::Ones(n, 5) + Hd * X;
      EXPECT_LE(max_abs(Y - expected), 1e-12 * (1.0 + max_abs(expected))) << "(dGd^T mu/dq2) X";
      Matrix numeric(n, 5);
      for (int j = 0; j < 5; ++j)
        numeric.col(j) = (Gdmu(q2 + s.eps * X.col(j)) - Gdmu(q2 - s.eps * X.col(j))) / (2 * s.eps);
      EXPECT_LT(relative_error(Y - Matrix::Ones(n, 5), numeric), 10 * s.tol)
          << "(dGd^T mu/dq2) X against differences";
    }
    if (claims.constant_hessian) {
      Matrix H2(n, n);
      con.hessian_contract(q2, 0.7, mu, H2);
      EXPECT_LE(max_abs(H2 - H), 1e-14 * (1.0 + H.norm())) << "constant Hessian";
      EXPECT_LE(max_abs(Hd - 0.5 * H), 1e-14 * (1.0 + H.norm())) << "constant Hessian: Hd = H/2";
    }
    // dg/dt at fixed q, and the acceleration bias: d2/ds2 g(q + s v, t + s).
    const double t = 0.3, h = 1e-4;
    Vector gt(m);
    con.time_derivative(q, t, gt);
    EXPECT_LT(relative_error(gt.head(mh), (g(q, t + s.eps) - g(q, t - s.eps)) / (2 * s.eps)), s.tol)
        << "dg/dt";
    const Vector v = v0 + random_vector(rng, n, cc.perturbation);
    Vector bias(m);
    con.acceleration_bias(q, v, t, bias);
    const Vector d2 = (g(q + h * v, t + h) - 2 * g(q, t) + g(q - h * v, t - h)) / (h * h);
    EXPECT_LT(relative_error(bias.head(mh), d2), 1e-5) << "acceleration bias";
  }
  // Joint coordinates: their count, and the rates as d/dt of the coordinates
  // along the consistent initial motion.
  const JointCoordinates* jc = joint_coordinates_of(con);
  const int k = jc ? jc->joint_coordinate_count() : 0;
  EXPECT_EQ(k, cc.joint_coordinates >= 0 ? cc.joint_coordinates : claims.joint_coordinates)
      << "joint coordinates";
  if (k > 0) {
    Vector pos(k), rate(k), pos_p(k), pos_m(k), unused(k);
    jc->joint_coordinates(q0, v0, pos, rate);
    const double e = 1e-6;
    jc->joint_coordinates(q0 + e * v0, v0, pos_p, unused);
    jc->joint_coordinates(q0 - e * v0, v0, pos_m, unused);
    for (int i = 0; i < k; ++i) {
      EXPECT_FALSE(jc->joint_coordinate_name(i).empty());
      EXPECT_NEAR(rate[i], (pos_p[i] - pos_m[i]) / (2 * e), 1e-7 * (1 + std::abs(rate[i])))
          << jc->joint_coordinate_name(i);
    }
  }
  // The per-step kernels do not allocate.
  if (kCountingMalloc) {
    const Vector q2 = q0 + 1e-3 * v0, mu = random_vector(rng, m);
    Vector gv(m), bias(m), scratch(2 * m);
    Matrix G(m, n), H(n, n), dS(2, n);
    Eigen::Vector2d sv;
    const long before = g_allocations.load();
    con.evaluate(q2, 0.0, gv);
    con.jacobian(q2, 0.0, G);
    con.hessian_contract(q2, 0.0, mu, H);
    con.discrete_gradient(q0, q2, 0.0, G);
    con.discrete_gradient_derivative(q0, q2, 0.0, mu, H);
    con.acceleration_bias(q2, v0, 0.0, bias);
    if (rolls) {
      con.rolling_slip(q0, q2, sv, dS);
      con.step_work(q0, q2, 0.0, 1e-3, mu, scratch);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in the per-step kernels";
  }
}

void check_potential(const Potential& pot, const Vector& q0, const ConformanceClaims& claims,
                     const ConformanceCase& cc, std::mt19937& rng) {
  const Index n = q0.size();
  const Scales s = scales_of(cc);
  EXPECT_EQ(pot.is_quadratic(), claims.quadratic) << "the quadratic claim";
  EXPECT_EQ(pot.has_zero_hessian(), claims.zero_hessian) << "the zero-Hessian claim";
  auto V = [&](const Vector& x) { return Vector::Constant(1, pot.energy(x)); };
  auto dV = [&](const Vector& x) {
    Vector out(n);
    pot.gradient(x, out);
    return out;
  };
  int trial = 0;
  for (const Vector& q : configurations(q0, cc.perturbation, rng)) {
    SCOPED_TRACE("configuration " + std::to_string(trial++));
    const Vector grad = dV(q);
    EXPECT_LT(relative_error(grad.transpose(), numeric_jacobian(V, q, 1, s.eps)), s.tol) << "dV";
    Matrix H(n, n);
    pot.hessian(q, H);
    EXPECT_LT(relative_error(H, numeric_jacobian(dV, q, n, s.eps)), s.tol) << "d2V";
    EXPECT_LE(max_abs(H - H.transpose()), 1e-14 * std::max(1.0, H.norm())) << "H symmetric";
    if (claims.zero_hessian) {
      EXPECT_EQ(max_abs(H), 0.0) << "zero Hessian";
    }
    const Vector q2 = q + random_vector(rng, n, std::max(cc.perturbation, 1e-6));
    Vector d12(n), d21(n);
    pot.discrete_gradient(q, q2, d12);
    pot.discrete_gradient(q2, q, d21);
    const double dE = pot.energy(q2) - pot.energy(q);
    EXPECT_LE(std::abs(d12.dot(q2 - q) - dE),
              1e-13 * (1.0 + std::abs(pot.energy(q)) + std::abs(dE)))
        << "dVd . (q2 - q1) = V(q2) - V(q1)";
    EXPECT_LE(max_abs(d12 - d21), 1e-13 * (1.0 + d12.norm())) << "dVd symmetric in (q1, q2)";
    if (claims.quadratic) {
      EXPECT_LE(max_abs(d12 - dV(0.5 * (q + q2))), 1e-13 * (1.0 + d12.norm()))
          << "quadratic: dVd is dV at the midpoint";
    }
    Matrix Hd(n, n);
    pot.discrete_gradient_derivative(q, q2, Hd);
    auto dVd = [&](const Vector& x) {
      Vector out(n);
      pot.discrete_gradient(q, x, out);
      return out;
    };
    EXPECT_LT(relative_error(Hd, numeric_jacobian(dVd, q2, n, s.eps)), 10 * s.tol)
        << "the discrete gradient's q2-derivative";
  }
}

void check_force(const Force& force, const Vector& q0, const Vector& v0, const ConformanceCase& cc,
                 std::mt19937& rng) {
  const Index n = q0.size();
  const Scales s = scales_of(cc);
  const double t = 0.4;
  for (const Vector& q : configurations(q0, cc.perturbation, rng)) {
    const Vector v = v0 + random_vector(rng, n, cc.perturbation);
    Matrix dq(n, n), dv(n, n);
    force.jacobians(q, v, t, dq, dv);
    auto Q_of_q = [&](const Vector& x) {
      Vector out(n);
      force.evaluate(x, v, t, out);
      return out;
    };
    auto Q_of_v = [&](const Vector& x) {
      Vector out(n);
      force.evaluate(q, x, t, out);
      return out;
    };
    EXPECT_LT(relative_error(dq, numeric_jacobian(Q_of_q, q, n, s.eps)), s.tol) << "dQ/dq";
    EXPECT_LT(relative_error(dv, numeric_jacobian(Q_of_v, v, n, s.eps)), s.tol) << "dQ/dv";
    // Its product with a tangent, where it provides its own: the matrices',
    // differences of Q along each column, and with Q from one evaluation.
    if (force.has_jacobians_times()) {
      Matrix X(n, 5);
      for (int j = 0; j < 5; ++j) X.col(j) = random_vector(rng, n);
      const double a = -0.37, b = 1.9;
      Matrix Y = Matrix::Ones(n, 5);
      force.add_jacobians_times(q, v, t, a, b, X, Y);
      const Matrix expected = Matrix::Ones(n, 5) + (a * dq + b * dv) * X;
      EXPECT_LE(max_abs(Y - expected), 1e-12 * (1.0 + max_abs(expected)))
          << "(a dQ/dq + b dQ/dv) X";
      Matrix numeric(n, 5);
      for (int j = 0; j < 5; ++j)
        numeric.col(j) = (a * (Q_of_q(q + s.eps * X.col(j)) - Q_of_q(q - s.eps * X.col(j))) +
                          b * (Q_of_v(v + s.eps * X.col(j)) - Q_of_v(v - s.eps * X.col(j)))) /
                         (2 * s.eps);
      EXPECT_LT(relative_error(Y - Matrix::Ones(n, 5), numeric), s.tol)
          << "(a dQ/dq + b dQ/dv) X against differences";
      Vector Q(n);
      Matrix Y2 = Matrix::Ones(n, 5);
      force.evaluate_with_jacobians_times(q, v, t, Q, a, b, X, Y2);
      EXPECT_LE(max_abs(Q - Q_of_q(q)), 1e-15 * (1.0 + max_abs(Q))) << "Q with the product";
      EXPECT_LE(max_abs(Y2 - Y), 1e-15 * (1.0 + max_abs(Y))) << "the product with Q";
    }
  }
}

// The local coordinates of an element, gathered from the whole state.
Vector local(const Element& e, const Vector& x) {
  Vector out(e.local_size());
  for (int i = 0; i < e.local_size(); ++i) out[i] = x[e.dofs()[static_cast<std::size_t>(i)]];
  return out;
}

template <class T>
const T* named(const std::vector<std::unique_ptr<T>>& list) {
  for (const auto& e : list)
    if (e->name() == "tested") return e.get();
  return nullptr;
}

// A joint's tree piece on its own (null_space.hpp) at local q, where its
// rows hold: relative_motion's derivative at nu = 0, dQ_A = 0 (central
// differences) is relative_twist(): [S nu]x for dR_rel, U_nu nu + U_w w for
// ds, and dR_rel does not move with dQ_A. Every motion from one
// motion_start() at q (as a step's evaluations from its base), taken into a
// start that held garbage: it must write all it reads.
void check_tree_piece(const TreeJoint& tj, const Vector& q) {
  const int k = tj.tree_coordinate_count();
  Matrix S(3, k), U_nu(3, k), U_w(3, 3);
  tj.relative_twist(q, S, U_w, U_nu);
  const double e = 1e-6, tol = 1e-8;
  Matrix3 dR_p, dR_m;
  Vector3 ds_p, ds_m;
  const Matrix3 none = Matrix3::Zero();
  MotionStart start = MotionStart::Constant(std::numeric_limits<double>::quiet_NaN());
  tj.motion_start(q, start);
  for (int i = 0; i < k; ++i) {
    const Vector nu = Vector::Unit(k, i) * e;
    tj.relative_motion_from(start, none, nu, dR_p, ds_p);
    tj.relative_motion_from(start, none, -nu, dR_m, ds_m);
    EXPECT_LE(max_abs((dR_p - dR_m) / (2 * e) - cross_matrix(S.col(i))), tol * (1 + S.norm()))
        << "d R_rel / d nu_" << i << " against [S]x";
    EXPECT_LE(max_abs((ds_p - ds_m) / (2 * e) - U_nu.col(i)), tol * (1 + U_nu.norm()))
        << "d ds / d nu_" << i << " against U_nu";
  }
  const Vector nu0 = Vector::Zero(k);
  for (int j = 0; j < 3; ++j) {
    const Vector3 w = Vector3::Unit(j) * e;
    tj.relative_motion_from(start, rotation_exp_increment(w), nu0, dR_p, ds_p);
    tj.relative_motion_from(start, rotation_exp_increment(-w), nu0, dR_m, ds_m);
    EXPECT_LE(max_abs((ds_p - ds_m) / (2 * e) - U_w.col(j)), tol * (1 + U_w.norm()))
        << "d ds / d w_A" << j << " against U_w";
    EXPECT_LE(max_abs((dR_p - dR_m) / (2 * e)), tol) << "d R_rel / d w_A" << j;
  }
}

// Every row's discrete gradient Gd(q1, q2), rows x coordinates.
Matrix discrete_gradient(const System& sys, const Vector& q1, const Vector& q2) {
  Matrix Gd = Matrix::Zero(sys.constraint_count(), sys.coordinate_count());
  for (std::size_t c = 0; c < sys.constraints().size(); ++c) {
    const Constraint& con = *sys.constraints()[c];
    Vector a(con.local_size()), b(con.local_size());
    gather(con, q1, a);
    gather(con, q2, b);
    Matrix local_Gd(con.rows(), con.local_size());
    con.discrete_gradient(a, b, 0.0, local_Gd);
    for (int j = 0; j < con.local_size(); ++j)
      Gd.block(sys.row_offset(c), con.dofs()[std::size_t(j)], con.rows(), 1) = local_Gd.col(j);
  }
  return Gd;
}

// The reduced step's pieces (null_space.hpp; docs/theory.md, reduced
// unknowns) on the fixture's whole model, for a body or joint that supplies
// one: the tree's reparametrization keeps every eliminated row to round-off
// for random increments, its derivative at zero increments is the
// null-space matrix P(q0) (central differences), P(q) annihilates the
// eliminated rows' Jacobian at random configurations off the constraints,
// as a step midpoint is, and the step's null-space matrix between two
// reparametrized ends annihilates their discrete gradient (the same thing
// for quadratic rows; the screw's helix is not).
void check_reduction(const Model& model, const Constraint* tested, std::mt19937& rng) {
  const System& sys = model.system;
  if (!reduced_not_applicable(sys).empty()) return;
  ReducedScheme scheme(sys, ReducedOptions{});
  scheme.initialize(model.initial.state);
  const std::vector<int>& rows = scheme.eliminated_rows();
  // A joint on a point (particle) side is no tree edge: it stays a cut row.
  bool rigid_sides = tested != nullptr;
  if (tested)
    for (int side = 0; side < 2; ++side)
      if (const Body* b = tree_joint_of(*tested)->side_body(side))
        rigid_sides &= movable_body_of(*b) && movable_body_of(*b)->twist_count() == 6;
  if (rigid_sides) {
    bool eliminated = false;
    for (int r : rows)
      eliminated |= r >= sys.row_offset(0) && sys.constraint_origin(r).component == tested->name();
    EXPECT_TRUE(eliminated) << "the joint supplies a tree piece but is not a tree edge";
  }
  const Vector& q0 = model.initial.state.q;
  const int n = sys.coordinate_count(), k = scheme.tree_unknown_count();
  Vector g(sys.constraint_count()), q2(n);
  Matrix G(sys.constraint_count(), n), P;
  for (int trial = 0; trial < 8; ++trial) {
    const Vector u = random_vector(rng, k, 0.5);
    scheme.reparametrize(q0, u, q2);
    sys.constraints(q2, 0.0, g);
    for (int r : rows)
      EXPECT_LE(std::abs(g[r]), 1e-14) << "reparametrized, " << sys.constraint_origin(r).component
                                       << " " << sys.constraint_origin(r).equation;
    // Midpoint of two reparametrized configurations: the rows do not hold there.
    const Vector qm = 0.5 * (q2 + q0) + random_vector(rng, n, 1e-2);
    scheme.null_space_matrix(qm, P);
    sys.constraint_jacobian(qm, 0.0, G);
    for (int r : rows)
      EXPECT_LE((G.row(r) * P).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + P.cwiseAbs().maxCoeff()))
          << "G P at a midpoint, " << sys.constraint_origin(r).component << " "
          << sys.constraint_origin(r).equation;
    // Two step ends on the constraints: Gd(q1, q2) P_d(q1, q2) = 0.
    Vector q1(n);
    scheme.reparametrize(q0, random_vector(rng, k, 0.5), q1);
    scheme.discrete_null_space_matrix(q1, q2, P);
    const Matrix Gd = discrete_gradient(sys, q1, q2);
    for (int r : rows)
      EXPECT_LE((Gd.row(r) * P).cwiseAbs().maxCoeff(), 1e-14 * (1.0 + P.cwiseAbs().maxCoeff()))
          << "Gd P between step ends, " << sys.constraint_origin(r).component << " "
          << sys.constraint_origin(r).equation;
  }
  // The reparametrization's tangent at q0 is P(q0).
  scheme.null_space_matrix(q0, P);
  const double e = 1e-6;
  Vector q_p(n), q_m(n);
  for (int i = 0; i < k; ++i) {
    scheme.reparametrize(q0, Vector::Unit(k, i) * e, q_p);
    scheme.reparametrize(q0, Vector::Unit(k, i) * -e, q_m);
    EXPECT_LE(((q_p - q_m) / (2 * e) - P.col(i)).cwiseAbs().maxCoeff(),
              1e-8 * (1.0 + P.cwiseAbs().maxCoeff()))
        << "d q / d u_" << i << " against P(q0)";
  }
}

// Every check of `type` on its fixture; a failure names the case.
void check_type(const ComponentType& type, const ComponentRegistry& registry) {
  if (!type.conformance) {
    ADD_FAILURE() << kind_name(type.kind) << " type '" << type.name
                  << "' is registered without a conformance fixture (ComponentType::conformance)";
    return;
  }
  if (type.conformance->cases.empty())
    ADD_FAILURE() << "the fixture of '" << type.name << "' has no cases";
  const ConformanceClaims& claims = type.conformance->claims;
  std::mt19937 rng(1234);
  for (const ConformanceCase& cc : type.conformance->cases) {
    SCOPED_TRACE(type.name + ": " + cc.label);
    const Model model = load_yaml_model_from_string(
        cc.model, "conformance/" + type.name + "/" + cc.label, registry);
    const System& sys = model.system;
    const Vector& q = model.initial.state.q;
    const Vector& v = model.initial.state.v;
    if (type.kind == ComponentKind::Body) {
      const Body* body = sys.find_body("tested");
      ASSERT_NE(body, nullptr) << "no body named 'tested'";
      EXPECT_EQ(body->type(), type.name);
      const Matrix& M = body->mass_matrix();
      EXPECT_LE(max_abs(M - M.transpose()), 0.0) << "M symmetric";
      EXPECT_EQ(Eigen::LLT<Matrix>(M).info(), Eigen::Success) << "M positive definite";
      const Index k = body->coordinate_count();
      for (const auto& rows : body->internal_constraints())
        check_constraint(*rows, q.segment(body->offset(), k), v.segment(body->offset(), k), claims,
                         cc, rng);
      if (const MovableBody* mb = movable_body_of(*body)) {
        // Its null-space product is its block's, at a configuration off its rows.
        const Vector qb = q.segment(body->offset(), k) + random_vector(rng, k, 0.1);
        Matrix T(k, mb->twist_count()), W(mb->twist_count(), 4), TW(k, 4);
        for (int j = 0; j < 4; ++j) W.col(j) = random_vector(rng, mb->twist_count());
        mb->null_space_block(qb, T);
        mb->null_space_times(qb, W, TW);
        EXPECT_LE(max_abs(TW - T * W), 1e-15 * (1.0 + max_abs(T * W))) << "T(q) W";
        // Its transposed products are its block's: T^T f, |T|^T s.
        const Vector f = random_vector(rng, k), s = random_vector(rng, k).cwiseAbs();
        Vector Tf(mb->twist_count()), Ts(mb->twist_count());
        mb->null_space_transpose_times(qb, f, s, Tf, Ts);
        EXPECT_LE(max_abs(Tf - T.transpose() * f),
                  1e-15 * (1.0 + double(k) * max_abs(T) * max_abs(f)))
            << "T(q)^T f";
        EXPECT_LE(max_abs(Ts - T.cwiseAbs().transpose() * s),
                  1e-15 * (1.0 + double(k) * max_abs(T) * max_abs(s)))
            << "|T(q)|^T s";
        // Finite motions from one increment_start() (into a start that held
        // garbage), at q off its rows by 1e-9: the centre moves by dx and
        // the moved configuration keeps the body's rows to round-off
        // (the start's projection takes the 1e-9 out).
        const Vector q_off = q.segment(body->offset(), k) + random_vector(rng, k, 1e-9);
        MotionStart start = MotionStart::Constant(std::numeric_limits<double>::quiet_NaN());
        mb->increment_start(q_off, start);
        for (int trial = 0; trial < 3; ++trial) {
          const Matrix3 dQ = mb->twist_count() == 6
                                 ? rotation_exp_increment(Vector3(random_vector(rng, 3, 0.5)))
                                 : Matrix3::Zero();
          const Vector3 dx = random_vector(rng, 3, 0.5);
          Vector dq(k);
          mb->increment_from(start, dQ, dx, dq);
          EXPECT_LE(max_abs(dq.head<3>() - dx), 0.0) << "the centre's increment";
          const Vector q_moved = q_off + dq;
          for (const auto& rows : body->internal_constraints()) {
            Vector g(rows->rows());
            rows->evaluate(q_moved, 0.0, g);
            EXPECT_LE(max_abs(g), 1e-14) << "the body's rows after a finite motion";
          }
        }
        check_reduction(model, nullptr, rng);
      }
      continue;
    }
    if (type.kind == ComponentKind::Joint || type.kind == ComponentKind::Surface) {
      const Constraint* con = named(sys.constraints());
      if (!con) con = named(sys.unilateral_constraints());  // contacts, joint limits
      ASSERT_NE(con, nullptr) << "no joint named 'tested'";
      if (type.kind == ComponentKind::Joint) {
        EXPECT_EQ(con->type(), type.name);
      }
      check_constraint(*con, local(*con, q), local(*con, v), claims, cc, rng);
      const TreeJoint* tj = tree_joint_of(*con);
      EXPECT_EQ(tj != nullptr, claims.tree_piece) << "the tree-piece claim (TreeJoint)";
      if (tj) {
        check_tree_piece(*tj, local(*con, q));
        check_reduction(model, con, rng);
      }
      continue;
    }
    const Potential* pot = named(sys.potentials());
    const Force* force = named(sys.forces());
    ASSERT_TRUE(pot || force) << "no effect named 'tested'";
    if (pot) {
      EXPECT_EQ(pot->type(), type.name);
      check_potential(*pot, local(*pot, q), claims, cc, rng);
    }
    if (force) check_force(*force, local(*force, q), local(*force, v), cc, rng);
  }
}

class TypeConformance : public ::testing::Test {
 public:
  TypeConformance(const ComponentType& type, const ComponentRegistry& registry)
      : type_(type), registry_(registry) {}
  void TestBody() override { check_type(type_, registry_); }

 private:
  const ComponentType& type_;
  const ComponentRegistry& registry_;
};

// The failures check_type() reports for `type`, captured (not failing this test).
std::vector<std::string> failures_of(const ComponentType& type, const ComponentRegistry& registry) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter capture(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    check_type(type, registry);
  }
  std::vector<std::string> out;
  for (int i = 0; i < results.size(); ++i) out.push_back(results.GetTestPartResult(i).message());
  return out;
}

bool any_contains(const std::vector<std::string>& messages, const std::string& part) {
  for (const std::string& m : messages)
    if (m.find(part) != std::string::npos) return true;
  return false;
}

// The suite's own guard: a type registered without a fixture fails it.
TEST(ConformanceSuite, ATypeWithoutAFixtureFails) {
  const ComponentRegistry registry = ComponentRegistry::builtin();
  ComponentType bare = *registry.find(ComponentKind::Joint, "revolute");
  bare.conformance.reset();
  const auto failures = failures_of(bare, registry);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_TRUE(any_contains(failures, "registered without a conformance fixture")) << failures[0];
}

// And a fixture whose claim is wrong fails it too: the torus claimed quadratic.
TEST(ConformanceSuite, AWrongClaimFails) {
  const ComponentRegistry registry = ComponentRegistry::builtin();
  ComponentType wrong = *registry.find(ComponentKind::Surface, "torus");
  wrong.conformance->claims.quadratic = true;
  const auto failures = failures_of(wrong, registry);
  EXPECT_TRUE(any_contains(failures, "the quadratic claim"));
  EXPECT_TRUE(any_contains(failures, "quadratic: Gd is G at the midpoint"));
}

// Every registered type and each of its fields is in the model-file docs
// (named as `key` or written as `key:`), so the docs and the descriptors
// cannot drift apart unnoticed.
TEST(ConformanceSuite, EveryTypeAndFieldIsDocumented) {
  std::string docs;
  for (const char* page : {"model-format.md", "effects.md", "rigid-bodies-and-joints.md"}) {
    std::ifstream f(std::string(HAMILTON_DOCS_DIR) + "/" + page);
    ASSERT_TRUE(f) << page;
    docs.append(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  auto documented = [&](const std::string& key) {
    return docs.find("`" + key + "`") != std::string::npos ||
           docs.find(key + ":") != std::string::npos ||
           docs.find("type: " + key) != std::string::npos;
  };
  const ComponentRegistry registry = ComponentRegistry::builtin();
  for (const ComponentType& t : registry.types()) {
    EXPECT_TRUE(documented(t.name)) << kind_name(t.kind) << " type '" << t.name << "'";
    for (const FieldSpec& f : t.fields)
      EXPECT_TRUE(documented(f.key)) << "field '" << f.key << "' of '" << t.name << "'";
  }
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // The fixtures' velocities are projected onto the constraints: not news here.
  hamilton::logger()->set_level(spdlog::level::off);
  static const hamilton::ComponentRegistry registry = hamilton::ComponentRegistry::builtin();
  for (const hamilton::ComponentType& type : registry.types())
    ::testing::RegisterTest(
        "Conformance", type.name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
        [&type]() -> ::testing::Test* { return new hamilton::TypeConformance(type, registry); });
  return RUN_ALL_TESTS();
}
