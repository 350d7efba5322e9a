// Every analytic derivative against central finite differences at random
// states: joints, effects, the surface particle, and the assembled step
// Jacobians of the Hamilton's-law and implicit schemes.

#include <gtest/gtest.h>

#include <random>

#include "bodies/surface_particle.hpp"
#include "bowl_system.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "support/finite_differences.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

using testing::make_bowl;

TEST(Jacobians, PointOnParaboloidRowGradientAndHessian) {
  std::mt19937 rng(1);
  for (double b : {0.5, 0.3, -0.2}) {
    auto bowl = make_bowl(0.5, b);
    const Constraint& c = *bowl.system.constraints().front();
    for (int trial = 0; trial < 5; ++trial) {
      const Vector q = random_vector(rng, 3, 2.0);
      Matrix G(1, 3);
      c.jacobian(q, 0.0, G);
      auto g = [&](const Vector& x) {
        Vector out(1);
        c.evaluate(x, 0.0, out);
        return out;
      };
      EXPECT_LT(relative_error(G, numeric_jacobian(g, q, 1)), 1e-8);
      Matrix H(3, 3);
      Vector mu(1);
      mu << 1.7;
      c.hessian_contract(q, 0.0, mu, H);
      auto Gmu = [&](const Vector& x) {
        Matrix Gx(1, 3);
        c.jacobian(x, 0.0, Gx);
        return Vector(mu[0] * Gx.row(0).transpose());
      };
      EXPECT_LT(relative_error(H, numeric_jacobian(Gmu, q, 3)), 1e-8);
      // Acceleration bias = v^T (d2g/dq2) v.
      const Vector v = random_vector(rng, 3);
      Vector bias(1);
      c.acceleration_bias(q, v, 0.0, bias);
      Vector one(1);
      one << 1.0;
      c.hessian_contract(q, 0.0, one, H);
      EXPECT_NEAR(bias[0], v.dot(H * v), 1e-12);
      // Discrete gradient identity: Gd (q2 - q1) = g(q2) - g(q1).
      const Vector q2 = random_vector(rng, 3, 2.0);
      Matrix Gd(1, 3);
      c.discrete_gradient(q, q2, 0.0, Gd);
      EXPECT_NEAR((Gd * (q2 - q)).value(), g(q2)[0] - g(q)[0], 1e-12);
    }
  }
}

TEST(Jacobians, GravityGradientAndDiscreteGradient) {
  std::mt19937 rng(2);
  auto bowl = make_bowl();
  const Potential& p = *bowl.system.potentials().front();
  const Vector q1 = random_vector(rng, 3), q2 = random_vector(rng, 3);
  Vector dV(3);
  p.gradient(q1, dV);
  auto V = [&](const Vector& x) {
    Vector out(1);
    out[0] = p.energy(x);
    return out;
  };
  EXPECT_LT(relative_error(dV.transpose(), numeric_jacobian(V, q1, 1)), 1e-9);
  p.discrete_gradient(q1, q2, dV);
  EXPECT_NEAR((q2 - q1).dot(dV), p.energy(q2) - p.energy(q1), 1e-12);
  // V = m g z with the paper's g: an independent expectation.
  EXPECT_NEAR(p.energy(Vector3(0.3, -2, 0.5)), 0.5 * testing::kPaperGravity, 1e-15);
}

TEST(Jacobians, ViscousDragJacobians) {
  std::mt19937 rng(3);
  auto bowl = make_bowl(0.5, 0.5, 0.7);
  const Force& f = *bowl.system.forces().front();
  const Vector q = random_vector(rng, 3), v = random_vector(rng, 3);
  Matrix dq(3, 3), dv(3, 3);
  f.jacobians(q, v, 0.0, dq, dv);
  auto Qv = [&](const Vector& x) {
    Vector out(3);
    f.evaluate(q, x, 0.0, out);
    return out;
  };
  auto Qq = [&](const Vector& x) {
    Vector out(3);
    f.evaluate(x, v, 0.0, out);
    return out;
  };
  EXPECT_LT(relative_error(dv, numeric_jacobian(Qv, v, 3)), 1e-9);
  EXPECT_LT(relative_error(dq, numeric_jacobian(Qq, q, 3)), 1e-9);
}

TEST(Jacobians, SurfaceParticleInverseMassDerivatives) {
  std::mt19937 rng(4);
  for (double b : {0.5, 0.3}) {
    SurfaceParticle sp(1.3, std::make_shared<Paraboloid>(0.5, b));
    const Eigen::Vector2d x = random_vector(rng, 2, 1.5);
    EXPECT_LT((sp.inverse_mass(x) * sp.mass_matrix(x) - Eigen::Matrix2d::Identity()).norm(), 1e-14);
    for (int k = 0; k < 2; ++k) {
      const double eps = 1e-6;
      Eigen::Vector2d xp = x, xm = x;
      xp[k] += eps;
      xm[k] -= eps;
      const Eigen::Matrix2d fd = (sp.inverse_mass(xp) - sp.inverse_mass(xm)) / (2 * eps);
      EXPECT_LT((sp.inverse_mass_derivative(x, k) - fd).norm(), 1e-8);
      for (int l = 0; l < 2; ++l) {
        Eigen::Vector2d yp = x, ym = x;
        yp[l] += eps;
        ym[l] -= eps;
        const Eigen::Matrix2d fd2 =
            (sp.inverse_mass_derivative(yp, k) - sp.inverse_mass_derivative(ym, k)) / (2 * eps);
        EXPECT_LT((sp.inverse_mass_second_derivative(x, k, l) - fd2).norm(), 1e-8);
      }
    }
  }
}

// The assembled Newton matrix of the step is the derivative of the residual.
TEST(Jacobians, HamiltonStepJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  for (auto placement : {ConstraintPlacement::EndPoint, ConstraintPlacement::MidPoint}) {
    for (double drag : {0.0, 0.4}) {
      auto bowl = make_bowl(0.5, 0.3, drag);
      HamiltonOptions o;
      o.placement = placement;
      HamiltonScheme scheme(bowl.system, o);
      scheme.initialize(bowl.initial);
      State s1 = bowl.initial;
      s1.v += random_vector(rng, 3, 0.3);
      const double h = 0.01;
      Vector y(4);
      y.head(3) = h * s1.v + random_vector(rng, 3, 1e-3);
      y[3] = 0.3 * h * h;
      EXPECT_LT(testing::step_jacobian_error(scheme, s1, h, y, 1e-7), 1e-7)
          << "placement " << int(placement) << " drag " << drag;
    }
  }
}

}  // namespace
}  // namespace hamilton

#include "schemes/implicit_scheme.hpp"

namespace hamilton {
namespace {

TEST(Jacobians, ImplicitStepJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(6);
  for (double b : {0.5, 0.3}) {
    auto bowl = testing::make_bowl(0.5, b);
    ImplicitScheme scheme(bowl.system, NewtonOptions{});
    Eigen::Vector4d z1(1.0, 0.2, 0.1, 0.3);
    const double h = 0.02;
    Vector y = z1 + random_vector(rng, 4, 0.05);
    EXPECT_LT(testing::step_jacobian_error(scheme, z1, h, y, 1e-7), 1e-8);
  }
}

}  // namespace
}  // namespace hamilton
