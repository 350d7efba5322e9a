// The effects library (springs, dampers, applied forces and torques), the
// quadric and torus surfaces, and the Gonzalez discrete gradient they rely
// on: every derivative against central finite differences at random states,
// the discrete-gradient identity for every potential and non-quadratic row,
// the physics of the end-point scheme (energy, momenta, period, energy
// balance with non-conservative forces, constraints), the YAML path with its
// error messages, and no heap allocation in a step.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bodies/particle.hpp"
#include "effects/applied_force.hpp"
#include "effects/applied_torque.hpp"
#include "effects/damper.hpp"
#include "effects/gravity.hpp"
#include "effects/spring.hpp"
#include "effects/time_function.hpp"
#include "effects/viscous_drag.hpp"
#include "hamilton/discrete_gradient.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/simulator.hpp"
#include "joints/point_on_surface.hpp"
#include "joints/polynomial_surface.hpp"
#include "joints/surface.hpp"
#include "model/component_registry.hpp"
#include "model/yaml_loader.hpp"
#include "support/counting_malloc.hpp"
#include "support/energy_balance.hpp"
#include "support/finite_differences.hpp"
#include "support/model_error.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

using ::testing::HasSubstr;
using ::testing::StartsWith;

// ------------------------------------------------------------------ helpers

// "p3" (through a stream: GCC 12 warns falsely, -Wrestrict, on "p" + to_string).
std::string numbered(const char* prefix, int i) {
  std::ostringstream s;
  s << prefix << i;
  return s.str();
}

Matrix3 random_rotation(std::mt19937& rng) {
  const Vector axis = random_vector(rng, 3);
  return Eigen::AngleAxisd(axis.norm() * 2.0, axis.normalized()).toRotationMatrix();
}

// A director rigid body as a test double (docs/theory.md, rigid bodies in directors), so that the
// torque and body-point effects can be checked on a body with extent before
// bodies/rigid_body exists: q = (phi, d1, d2, d3), x(xi) = phi + xi_k d_k,
// mass matrix blockdiag(m I, E_11 I, E_22 I, E_33 I) for a diagonal inertia
// J, E = tr(J)/2 I - J. No internal rows: not for simulation.
class TestDirectorBody final : public Body {
 public:
  TestDirectorBody(std::string name, double mass, const Vector3& inertia)
      : Body(std::move(name)), mass_(mass), M_(Matrix::Zero(12, 12)) {
    const Vector3 E = Vector3::Constant(0.5 * inertia.sum()) - inertia;
    M_.topLeftCorner(3, 3) = mass * Matrix3::Identity();
    for (int k = 0; k < 3; ++k) M_.block(3 + 3 * k, 3 + 3 * k, 3, 3) = E[k] * Matrix3::Identity();
  }
  std::string_view type() const override { return "test_director"; }
  int coordinate_count() const override { return 12; }
  std::string coordinate_name(int i) const override { return numbered("c", i); }
  const Matrix& mass_matrix() const override { return M_; }
  double mass() const override { return mass_; }
  Matrix point_map(const Vector3& xi) const override {
    Matrix B(3, 12);
    B << Matrix3::Identity(), xi[0] * Matrix3::Identity(), xi[1] * Matrix3::Identity(),
        xi[2] * Matrix3::Identity();
    return B;
  }
  bool has_extent() const override { return true; }

 private:
  double mass_;
  Matrix M_;
};

// q of a director body at position phi with orientation R.
Vector director_coordinates(const Vector3& phi, const Matrix3& R) {
  Vector q(12);
  q << phi, R.col(0), R.col(1), R.col(2);
  return q;
}

// The built-in registry, which includes the effect components.
ComponentRegistry effect_registry() { return ComponentRegistry::builtin(); }

// =========================================================== discrete gradient

// f(q) = exp(a . q) + |q|^4 + sin(q0 q1): smooth and far from quadratic.
struct TestFunction {
  Vector a;
  double value(const Vector& q) const {
    return std::exp(a.dot(q)) + std::pow(q.squaredNorm(), 2) + std::sin(q[0] * q[1]);
  }
  Vector gradient(const Vector& q) const {
    Vector g = std::exp(a.dot(q)) * a + 4.0 * q.squaredNorm() * q;
    g[0] += std::cos(q[0] * q[1]) * q[1];
    g[1] += std::cos(q[0] * q[1]) * q[0];
    return g;
  }
  Matrix hessian(const Vector& q) const {
    const Index n = q.size();
    Matrix H = std::exp(a.dot(q)) * a * a.transpose() + 8.0 * q * q.transpose() +
               4.0 * q.squaredNorm() * Matrix::Identity(n, n);
    const double c = std::cos(q[0] * q[1]), s = std::sin(q[0] * q[1]);
    H(0, 0) += -s * q[1] * q[1];
    H(1, 1) += -s * q[0] * q[0];
    H(0, 1) += c - s * q[0] * q[1];
    H(1, 0) += c - s * q[0] * q[1];
    return H;
  }
  Vector dG(const Vector& q1, const Vector& q2) const {
    Vector out(q1.size());
    gonzalez_discrete_gradient(q1, q2, 1.0, value(q1), value(q2), gradient(0.5 * (q1 + q2)), out);
    return out;
  }
  Matrix dG_dq2(const Vector& q1, const Vector& q2) const {
    Matrix J(q1.size(), q1.size());
    const Vector qm = 0.5 * (q1 + q2);
    gonzalez_discrete_gradient_derivative(q1, q2, 1.0, value(q1), value(q2), gradient(qm),
                                          gradient(q2), hessian(qm), J);
    return J;
  }
};

TEST(DiscreteGradient, TestFunctionDerivativesAreRight) {
  std::mt19937 rng(11);
  const TestFunction f{random_vector(rng, 4, 0.5)};
  const Vector q = random_vector(rng, 4);
  auto value = [&](const Vector& x) { return Vector::Constant(1, f.value(x)); };
  auto gradient = [&](const Vector& x) { return f.gradient(x); };
  EXPECT_LT(relative_error(f.gradient(q).transpose(), numeric_jacobian(value, q, 1)), 1e-9);
  EXPECT_LT(relative_error(f.hessian(q), numeric_jacobian(gradient, q, 4)), 1e-8);
}

TEST(DiscreteGradient, IdentityHoldsToRoundOff) {
  std::mt19937 rng(12);
  const TestFunction f{random_vector(rng, 4, 0.5)};
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vector q1 = random_vector(rng, 4);
    const double size = std::pow(10.0, -4.0 * (trial % 5) / 4.0);  // steps 1 .. 1e-4
    const Vector q2 = q1 + random_vector(rng, 4, size);
    const double df = f.value(q2) - f.value(q1);
    const double scale = std::abs(f.value(q1)) + std::abs(f.value(q2));
    worst = std::max(worst, std::abs(f.dG(q1, q2).dot(q2 - q1) - df) / scale);
    // Symmetric in its arguments.
    EXPECT_LT((f.dG(q1, q2) - f.dG(q2, q1)).norm(), 1e-12 * f.dG(q1, q2).norm());
  }
  EXPECT_LT(worst, 1e-15);
  std::printf("[ measured ] Gonzalez identity, worst |dG.dq - df| / |f|: %.2e\n", worst);
}

TEST(DiscreteGradient, DerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(13);
  const TestFunction f{random_vector(rng, 4, 0.5)};
  for (int trial = 0; trial < 10; ++trial) {
    const Vector q1 = random_vector(rng, 4);
    const Vector q2 = q1 + random_vector(rng, 4, trial < 5 ? 0.5 : 0.01);
    auto dG = [&](const Vector& x) { return f.dG(q1, x); };
    EXPECT_LT(relative_error(f.dG_dq2(q1, q2), numeric_jacobian(dG, q2, 4, 1e-7)), 1e-7)
        << "trial " << trial;
  }
}

// As q2 -> q1, dG -> grad f(qm) with an O(|dq|^2) difference, then exactly
// (the midpoint fallback below cbrt(eps) L); the identity holds throughout.
TEST(DiscreteGradient, TendsToTheMidpointGradientAsTheStepVanishes) {
  std::mt19937 rng(14);
  const TestFunction f{random_vector(rng, 4, 0.5)};
  const Vector q1 = random_vector(rng, 4);
  const Vector dir = random_vector(rng, 4).normalized();
  double previous = 0.0;
  for (int k = 1; k <= 12; ++k) {
    const double size = std::pow(10.0, -k);
    const Vector q2 = q1 + size * dir;
    const Vector gm = f.gradient(0.5 * (q1 + q2));
    const double diff = (f.dG(q1, q2) - gm).norm();
    const bool midpoint = gonzalez_uses_midpoint(q1, q2, 1.0);
    EXPECT_EQ(midpoint, size <= std::cbrt(std::numeric_limits<double>::epsilon())) << size;
    if (midpoint) {
      EXPECT_EQ(diff, 0.0) << size;
      // The derivative is then H(qm)/2.
      EXPECT_LT((f.dG_dq2(q1, q2) - 0.5 * f.hessian(0.5 * (q1 + q2))).norm(), 1e-15);
    } else if (k >= 3 && k <= 4) {
      EXPECT_NEAR(previous / diff, 100.0, 5.0) << size;  // O(|dq|^2)
    }
    previous = diff;
    EXPECT_NEAR(f.dG(q1, q2).dot(q2 - q1), f.value(q2) - f.value(q1),
                1e-15 * std::abs(f.value(q1)));
  }
  // Exactly the midpoint gradient at q2 = q1.
  EXPECT_EQ((f.dG(q1, q1) - f.gradient(q1)).norm(), 0.0);
}

// ============================================================ time functions

TEST(TimeFunctions, Values) {
  const TimeFunction c(TimeFunction::Constant{2.5});
  EXPECT_EQ(c(-3.0), 2.5);
  const TimeFunction s(TimeFunction::Sine{2.0, 0.5, 0.25, 1.0});
  EXPECT_NEAR(s(0.3), 1.0 + 2.0 * std::sin(2 * std::numbers::pi * 0.5 * 0.3 + 0.25), 1e-15);
  const TimeFunction r(TimeFunction::Ramp{2.0, 1.0, std::nullopt});
  EXPECT_EQ(r(0.5), 0.0);
  EXPECT_DOUBLE_EQ(r(2.5), 3.0);
  const TimeFunction rs(TimeFunction::Ramp{-2.0, 1.0, -1.0});
  EXPECT_DOUBLE_EQ(rs(1.25), -0.5);
  EXPECT_DOUBLE_EQ(rs(9.0), -1.0);
  const TimeFunction t(TimeFunction::Table{{0.0, 1.0, 3.0}, {1.0, 3.0, -1.0}});
  EXPECT_EQ(t(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(t(0.5), 2.0);
  EXPECT_DOUBLE_EQ(t(1.0), 3.0);
  EXPECT_DOUBLE_EQ(t(2.0), 1.0);
  EXPECT_EQ(t(5.0), -1.0);
  const TimeFunction one(TimeFunction::Table{{1.0}, {4.0}});
  EXPECT_EQ(one(0.0), 4.0);
  EXPECT_EQ(one(2.0), 4.0);
}

TEST(TimeFunctions, BadParametersAreRefused) {
  EXPECT_THROW(TimeFunction(TimeFunction::Sine{1.0, -1.0, 0.0, 0.0}), ModelError);
  EXPECT_THROW(TimeFunction(TimeFunction::Ramp{1.0, 0.0, -1.0}), ModelError);
  EXPECT_THROW(TimeFunction(TimeFunction::Table{{0.0, 0.0}, {1.0, 2.0}}), ModelError);
  EXPECT_THROW(TimeFunction(TimeFunction::Table{{0.0, 1.0}, {1.0}}), ModelError);
  EXPECT_THROW(TimeFunction(TimeFunction::Table{{}, {}}), ModelError);
}

// ================================================ conformance: every potential

// The bodies and one element under test, built fresh per case.
struct Case {
  std::string label;
  std::vector<std::unique_ptr<Body>> bodies;
  std::unique_ptr<Potential> potential;
  std::unique_ptr<Force> force;
  std::unique_ptr<Constraint> constraint;
  int size = 0;  // local coordinates
  double q_scale = 1.0;
};

Case particles_case(const std::string& label, int count) {
  Case c;
  c.label = label;
  for (int i = 0; i < count; ++i)
    c.bodies.push_back(std::make_unique<Particle>(numbered("p", i), 1.0 + i));
  c.size = 3 * count;
  return c;
}

// The spring's discrete gradient is the invariant-based one: it tends to the
// exact gradient at q2 = q1 and acts along the mean separation.
TEST(Spring, DiscreteGradientIsCentralAndTendsToTheGradient) {
  Particle a("a", 1.0), b("b", 2.0);
  const LinearSpring s("s", PointPair("s", {&a, Vector3::Zero()}, {&b, Vector3::Zero()}), 30.0,
                       0.7);
  std::mt19937 rng(22);
  const Vector q1 = random_vector(rng, 6), q2 = random_vector(rng, 6);
  Vector g(6), dV(6);
  s.gradient(q1, g);
  s.discrete_gradient(q1, q1, dV);
  EXPECT_LT((g - dV).norm(), 1e-14 * g.norm());
  s.discrete_gradient(q1, q2, dV);
  const Vector3 dm = 0.5 * (s.ends().separation(q1) + s.ends().separation(q2));
  EXPECT_LT((dV.head(3) + dV.tail(3)).norm(), 1e-14 * dV.norm());  // equal and opposite
  EXPECT_LT(Vector3(dV.head(3)).cross(dm).norm(), 1e-14 * dV.norm() * dm.norm());
}

// ============================================= forces (derivatives: the conformance suite)

std::vector<Case> force_cases() {
  std::vector<Case> out;
  {
    Case c = particles_case("damper between particles", 2);
    c.force = std::make_unique<LinearDamper>(
        "d",
        PointPair("d", {c.bodies[0].get(), Vector3::Zero()}, {c.bodies[1].get(), Vector3::Zero()}),
        0.8);
    out.push_back(std::move(c));
  }
  {
    Case c = particles_case("damper to a world point", 1);
    c.force = std::make_unique<LinearDamper>(
        "d", PointPair("d", {c.bodies[0].get(), Vector3::Zero()}, {nullptr, Vector3(1, 2, 3)}),
        0.8);
    out.push_back(std::move(c));
  }
  {
    Case c;
    c.label = "damper between director-body points";
    c.bodies.push_back(std::make_unique<TestDirectorBody>("r0", 1.0, Vector3(0.1, 0.2, 0.25)));
    c.bodies.push_back(std::make_unique<TestDirectorBody>("r1", 2.0, Vector3(0.3, 0.2, 0.25)));
    c.force =
        std::make_unique<LinearDamper>("d",
                                       PointPair("d", {c.bodies[0].get(), Vector3(0.3, -0.1, 0.2)},
                                                 {c.bodies[1].get(), Vector3(-0.5, 0.0, 0.1)}),
                                       1.3);
    c.size = 24;
    out.push_back(std::move(c));
  }
  {
    Case c = particles_case("applied sine force", 1);
    TimeFunction3 f{TimeFunction(TimeFunction::Sine{1.0, 2.0, 0.3, 0.5}),
                    TimeFunction(TimeFunction::Constant{-1.0}),
                    TimeFunction(TimeFunction::Table{{0.0, 1.0}, {0.0, 2.0}})};
    c.force = std::make_unique<AppliedForce>("f", *c.bodies[0], Vector3::Zero(), f);
    out.push_back(std::move(c));
  }
  {
    Case c;
    c.label = "applied force at a director-body point";
    c.bodies.push_back(std::make_unique<TestDirectorBody>("r0", 1.0, Vector3(0.1, 0.2, 0.25)));
    TimeFunction3 f{TimeFunction(TimeFunction::Ramp{2.0, 0.1, std::nullopt}),
                    TimeFunction(TimeFunction::Constant{-1.0}),
                    TimeFunction(TimeFunction::Constant{0.5})};
    c.force = std::make_unique<AppliedForce>("f", *c.bodies[0], Vector3(0.2, 0.1, -0.3), f);
    c.size = 12;
    out.push_back(std::move(c));
  }
  {
    Case c;
    c.label = "applied torque on a director body";
    c.bodies.push_back(std::make_unique<TestDirectorBody>("r0", 1.0, Vector3(0.1, 0.2, 0.25)));
    TimeFunction3 tau{TimeFunction(TimeFunction::Constant{0.3}),
                      TimeFunction(TimeFunction::Sine{1.0, 1.5, 0.0, 0.0}),
                      TimeFunction(TimeFunction::Constant{-0.7})};
    c.force = std::make_unique<AppliedTorque>("t", *c.bodies[0], tau);
    c.size = 12;
    out.push_back(std::move(c));
  }
  {
    Case c = particles_case("viscous drag", 1);
    c.force = std::make_unique<ViscousDrag>("v", *c.bodies[0], Vector3::Zero(), 0.4);
    out.push_back(std::move(c));
  }
  return out;
}

// A damper only removes energy: v . Q(q, v) <= 0 at any state.
TEST(Damper, PowerIsNeverPositive) {
  std::mt19937 rng(32);
  for (Case& c : force_cases()) {
    if (c.force->type() != "damper") continue;
    for (int trial = 0; trial < 100; ++trial) {
      const Vector q = random_vector(rng, c.size), v = random_vector(rng, c.size);
      Vector Q(c.size);
      c.force->evaluate(q, v, 0.0, Q);
      EXPECT_LE(v.dot(Q), 0.0) << c.label;
    }
  }
}

// docs/theory.md, rigid bodies in directors: Q = (0, tau x d1, tau x d2, tau x d3)/2 for directors,
// and Q . dq = tau . dtheta for an infinitesimal rotation dd_k = dtheta x d_k.
TEST(Torque, DirectorFormulaAndVirtualWork) {
  std::mt19937 rng(33);
  const TestDirectorBody body("r", 2.0, Vector3(0.1, 0.2, 0.25));
  const Vector3 tau(0.3, -1.2, 0.7);
  const AppliedTorque torque(
      "t", body,
      {TimeFunction(TimeFunction::Constant{tau.x()}), TimeFunction(TimeFunction::Constant{tau.y()}),
       TimeFunction(TimeFunction::Constant{tau.z()})});
  for (int trial = 0; trial < 10; ++trial) {
    const Matrix3 R = random_rotation(rng);
    const Vector q = director_coordinates(Vector3(random_vector(rng, 3)), R);
    Vector Q(12);
    torque.evaluate(q, Vector::Zero(12), 0.0, Q);
    Vector expected(12);
    expected << Vector3::Zero(), 0.5 * tau.cross(R.col(0)), 0.5 * tau.cross(R.col(1)),
        0.5 * tau.cross(R.col(2));
    EXPECT_LT((Q - expected).norm(), 1e-15);
    const Vector3 dtheta = random_vector(rng, 3);
    Vector dq(12);
    dq << Vector3(random_vector(rng, 3)), dtheta.cross(R.col(0)), dtheta.cross(R.col(1)),
        dtheta.cross(R.col(2));
    EXPECT_NEAR(Q.dot(dq), tau.dot(dtheta), 1e-14);
  }
}

TEST(Torque, RefusedOnAParticle) {
  const Particle p("ball", 1.0);
  try {
    AppliedTorque("spin", p, {});
    ADD_FAILURE() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("body 'ball' is a particle, which has no orientation"));
  }
}

TEST(PointPair, RefusesDegenerateEnds) {
  const Particle p("p", 1.0);
  EXPECT_THROW(PointPair("s", {nullptr, Vector3::Zero()}, {nullptr, Vector3::UnitX()}), ModelError);
  EXPECT_THROW(PointPair("s", {&p, Vector3::Zero()}, {&p, Vector3::Zero()}), ModelError);
  // A particle has only its own position.
  EXPECT_THROW(PointPair("s", {&p, Vector3::UnitX()}, {nullptr, Vector3::Zero()}), ModelError);
  EXPECT_THROW(LinearSpring("s", PointPair("s", {&p, Vector3::Zero()}, {nullptr, Vector3::Zero()}),
                            -1.0, 0.0),
               ModelError);
}

// ================================================================= surfaces

// x^4 + y^4 + z^4 + 0.3 x y z + 0.2 x^2 - 1 = 0 about `centre`: a quartic
// with mixed and odd terms (every derivative path of the monomials is used).
std::shared_ptr<const Surface> superellipsoid(const Vector3& centre) {
  using T = PolynomialSurface::Term;
  return std::make_shared<PolynomialSurface>(
      std::vector<T>{T{1.0, {4, 0, 0}}, T{1.0, {0, 4, 0}}, T{1.0, {0, 0, 4}}, T{0.3, {1, 1, 1}},
                     T{0.2, {2, 0, 0}}, T{-1.0, {0, 0, 0}}},
      centre, 1.0);
}

// Known points lie on each surface (their derivatives and claims: the
// conformance suite, tests/test_conformance.cpp).
TEST(AllSurfaces, KnownPointsAndShapes) {
  const auto e = Quadric::ellipsoid(Vector3(1, 2, 3), Vector3(2, 3, 4));
  EXPECT_NEAR(e.value(Vector3(3, 2, 3)), 0.0, 1e-15);
  EXPECT_NEAR(e.value(Vector3(1, 2, -1)), 0.0, 1e-15);
  EXPECT_LT(e.value(Vector3(1, 2, 3)), 0.0);  // inside
  const auto s = Quadric::sphere(Vector3(0, 0, 1), 2.0);
  EXPECT_NEAR(s.value(Vector3(0, 2, 1)), 0.0, 1e-15);
  EXPECT_NEAR(s.value(Vector3(0, 2.001, 1)), 0.001, 1e-6);  // about the distance
  const auto p = Quadric::plane(Vector3(0, 0, 1), Vector3(0, 0, 2));
  EXPECT_DOUBLE_EQ(p.value(Vector3(5, -3, 3.5)), 2.5);  // signed distance
  const auto c = Quadric::cylinder(Vector3(0, 0, 0), Vector3(0, 0, 3), 1.5);
  EXPECT_NEAR(c.value(Vector3(1.5, 0, 7)), 0.0, 1e-15);
  EXPECT_NEAR(c.value(Vector3(0, 1.501, -2)), 0.001, 1e-6);
  const Torus t(Vector3::Zero(), Vector3::UnitZ(), 1.0, 0.4);
  for (double x : {1.4, 0.6}) EXPECT_NEAR(t.value(Vector3(x, 0, 0)), 0.0, 1e-15);
  EXPECT_NEAR(t.value(Vector3(0, 1, 0.4)), 0.0, 1e-15);
  EXPECT_NEAR(t.value(Vector3(1.401, 0, 0)), 0.001 * 1.4, 1e-5);
  // A polynomial of degree 2 is a quadric: the unit sphere x^2 + y^2 + z^2 - 1.
  using T = PolynomialSurface::Term;
  const PolynomialSurface ball(
      {T{1, {2, 0, 0}}, T{1, {0, 2, 0}}, T{1, {0, 0, 2}}, T{-1, {0, 0, 0}}}, Vector3::Zero(), 1.0);
  EXPECT_TRUE(ball.is_quadratic());
  EXPECT_NEAR(ball.value(Vector3(0.6, 0.0, 0.8)), 0.0, 1e-15);
  EXPECT_THROW(PolynomialSurface({T{1, {0, 0, 0}}}, Vector3::Zero(), 1.0), ModelError);
  EXPECT_THROW(PolynomialSurface({T{1, {-1, 0, 0}}}, Vector3::Zero(), 1.0), ModelError);
  EXPECT_THROW(PolynomialSurface({}, Vector3::Zero(), 1.0), ModelError);
  EXPECT_THROW(Quadric::sphere(Vector3::Zero(), 0.0), ModelError);
  EXPECT_THROW(Quadric::plane(Vector3::Zero(), Vector3::Zero()), ModelError);
  EXPECT_THROW(Torus(Vector3::Zero(), Vector3::UnitZ(), 1.0, 1.0), ModelError);
}

// ================================================================== physics

// Records, per step, the energy change, the discrete work of the system's
// forces dq . Q(qm, vm, tm), and the linear and angular momentum of the
// particles (about the origin).
class StepRecorder final : public Observer {
 public:
  explicit StepRecorder(const System& s) : sys(s) {}
  void on_start(const System&, const State& s0) override {
    last = s0;
    E0 = sys.energy(s0.q, s0.v);
    p0 = momentum(s0);
    L0 = angular_momentum(s0);
  }
  void on_step(const State& s, const Sample&, const MetricsAccumulator&) override {
    const double work = testing::discrete_work(sys, last, s);
    const double dE = sys.energy(s.q, s.v) - sys.energy(last.q, last.v);
    worst_balance = std::max(worst_balance, std::abs(dE - work));
    max_increase = std::max(max_increase, dE);
    total_work += work;
    min_work = std::min(min_work, work);
    worst_momentum = std::max(worst_momentum, (momentum(s) - p0).norm());
    worst_angular = std::max(worst_angular, (angular_momentum(s) - L0).norm());
    last = s;
  }
  Vector3 momentum(const State& s) const {
    Vector3 p = Vector3::Zero();
    for (const auto& b : sys.bodies()) p += b->mass() * s.v.segment<3>(b->offset());
    return p;
  }
  Vector3 angular_momentum(const State& s) const {
    Vector3 L = Vector3::Zero();
    for (const auto& b : sys.bodies())
      L += b->mass() *
           Vector3(s.q.segment<3>(b->offset())).cross(Vector3(s.v.segment<3>(b->offset())));
    return L;
  }

  const System& sys;
  State last;
  double E0 = 0.0;
  Vector3 p0, L0;
  double worst_balance = 0.0, max_increase = -1e300, total_work = 0.0, min_work = 0.0;
  double worst_momentum = 0.0, worst_angular = 0.0;
};

RunSummary run(const System& system, const State& s0, double dt, long steps, double energy_scale,
               Observer* obs = nullptr) {
  HamiltonScheme scheme(system, HamiltonOptions{});
  RunOptions o;
  o.dt = dt;
  o.duration = dt * double(steps);
  o.energy_scale = energy_scale;
  return simulate(system, scheme, s0, o, obs);
}

struct TwoParticles {
  System system;
  State initial;
};

// Particles a (1 kg) and b (2 kg) joined by a spring k = 50 N/m, L0 = 1 m,
// optionally with a damper c between the same points; no gravity.
TwoParticles two_particle_oscillator(const Vector& q0, const Vector& v0, double damping = 0.0) {
  TwoParticles s;
  auto& a = s.system.emplace_body<Particle>("a", 1.0);
  auto& b = s.system.emplace_body<Particle>("b", 2.0);
  const Attachment A{&a, Vector3::Zero()}, B{&b, Vector3::Zero()};
  s.system.add_potential(
      std::make_unique<LinearSpring>("spring", PointPair("spring", A, B), 50.0, 1.0));
  if (damping > 0.0)
    s.system.add_force(
        std::make_unique<LinearDamper>("damper", PointPair("damper", A, B), damping));
  s.system.finalize();
  s.initial.q = q0;
  s.initial.v = v0;
  return s;
}

// (a) Energy to ~1e-13 over 1e4 steps; linear and angular momentum to
// round-off, in a tumbling, stretching motion.
TEST(SpringPhysics, TwoParticleOscillatorConservesEnergyAndMomenta) {
  Vector q0(6), v0(6);
  q0 << 0.1, -0.2, 0.05, 1.3, 0.1, 0.2;
  v0 << 0.3, 0.8, -0.1, -0.2, -0.4, 0.35;
  auto s = two_particle_oscillator(q0, v0);
  StepRecorder rec(s.system);
  const double E0 = s.system.energy(q0, v0);
  const RunSummary r = run(s.system, s.initial, 1e-3, 10000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(r.energy.max_abs, 1e-13);
  // Round-off accumulates as a random walk: ~ sqrt(N) eps after N steps.
  const double p_scale = rec.p0.norm(), L_scale = rec.L0.norm();
  EXPECT_LT(rec.worst_momentum / p_scale, 1e-13);
  EXPECT_LT(rec.worst_angular / L_scale, 1e-13);
  std::printf(
      "[ measured ] 2-particle spring, 1e4 steps: max |dE|/E0 %.2e, |dp|/|p| %.2e, |dL|/|L| %.2e, "
      "Newton max %d\n",
      r.energy.max_abs, rec.worst_momentum / p_scale, rec.worst_angular / L_scale,
      r.newton_iterations_max);
}

// Period of the stretching mode along a line: 2 pi sqrt(mu/k) with a
// second-order error, exactly the implicit midpoint rule's discrete period
// 2 pi h / (2 atan(omega h / 2)) (along a line the invariant-based gradient is
// the linear spring's midpoint force).
TEST(SpringPhysics, PeriodIsSecondOrderAccurate) {
  const double mu = 1.0 * 2.0 / 3.0, k = 50.0, omega = std::sqrt(k / mu);
  const double T = 2 * std::numbers::pi / omega;
  std::vector<double> errors;
  for (double h : {4e-3, 2e-3, 1e-3}) {
    Vector q0(6), v0 = Vector::Zero(6);
    q0 << 0, 0, 0, 1.2, 0, 0;
    auto s = two_particle_oscillator(q0, v0);
    HamiltonScheme scheme(s.system, HamiltonOptions{});
    scheme.initialize(s.initial);
    // Upward zero crossings of l - L0, located by linear interpolation
    // (its error is O(h^3) where the second derivative vanishes).
    std::vector<double> crossings;
    double prev = 0.2, t_prev = 0.0;
    while (crossings.size() < 11) {
      ASSERT_TRUE(scheme.advance(h).ok());
      const auto& st = scheme.state();
      const double x = (st.q.segment<3>(3) - st.q.segment<3>(0)).norm() - 1.0;
      if (prev < 0.0 && x >= 0.0) crossings.push_back(t_prev + h * (-prev) / (x - prev));
      prev = x;
      t_prev = st.t;
    }
    const double measured = (crossings.back() - crossings.front()) / 10.0;
    const double discrete = 2 * std::numbers::pi * h / (2 * std::atan(omega * h / 2));
    EXPECT_NEAR(measured / discrete, 1.0, 1e-7) << h;
    errors.push_back(measured / T - 1.0);
    std::printf("[ measured ] spring period h = %g: T_h/T - 1 = %.3e (midpoint rule: %.3e)\n", h,
                measured / T - 1.0, discrete / T - 1.0);
  }
  EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.05);
  EXPECT_NEAR(errors[1] / errors[2], 4.0, 0.05);
  EXPECT_GT(errors[2], 0.0);  // the midpoint rule lengthens the period
}

// (b) With a damper: energy never increases, and each step loses exactly the
// damper's discrete work dq . Q(qm, vm).
TEST(SpringPhysics, DampedOscillatorLosesExactlyTheDamperWork) {
  Vector q0(6), v0(6);
  q0 << 0.1, -0.2, 0.05, 1.3, 0.1, 0.2;
  v0 << 0.3, 0.8, -0.1, -0.2, -0.4, 0.35;
  auto s = two_particle_oscillator(q0, v0, 0.6);
  StepRecorder rec(s.system);
  const double E0 = s.system.energy(q0, v0);
  const RunSummary r = run(s.system, s.initial, 1e-3, 10000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(rec.worst_balance / E0, 1e-12);
  EXPECT_LE(rec.max_increase, 0.0);
  EXPECT_LT(rec.total_work, -0.1 * E0);  // the damper did remove energy
  // The damper is internal: momenta are still conserved.
  EXPECT_LT(rec.worst_momentum / rec.p0.norm(), 1e-13);
  EXPECT_LT(rec.worst_angular / rec.L0.norm(), 1e-13);
  std::printf(
      "[ measured ] damped spring, 1e4 steps: worst |dE - W|/E0 %.2e, largest dE %.2e J, "
      "energy lost %.3f of E0\n",
      rec.worst_balance / E0, rec.max_increase, -rec.total_work / E0);
}

// (c) A sine force on a particle held by a spring to a world point: each
// step's energy change is the force's discrete work f(tm) . dx.
TEST(ForcePhysics, SineForceEnergyBalancePerStep) {
  System sys;
  auto& p = sys.emplace_body<Particle>("p", 1.5);
  sys.add_potential(std::make_unique<LinearSpring>(
      "spring", PointPair("spring", {nullptr, Vector3::Zero()}, {&p, Vector3::Zero()}), 20.0, 0.5));
  sys.add_force(std::make_unique<AppliedForce>(
      "push", p, Vector3::Zero(),
      TimeFunction3{TimeFunction(TimeFunction::Sine{2.0, 1.3, 0.2, 0.0}),
                    TimeFunction(TimeFunction::Constant{0.0}),
                    TimeFunction(TimeFunction::Sine{1.0, 0.7, 0.0, 0.5})}));
  sys.finalize();
  State s0;
  s0.q = Vector3(0.6, 0.1, 0.0);
  s0.v = Vector3(0.0, 0.5, 0.2);
  StepRecorder rec(sys);
  const double E0 = sys.energy(s0.q, s0.v);
  const RunSummary r = run(sys, s0, 1e-3, 10000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(rec.worst_balance / E0, 1e-12);
  EXPECT_GT(r.energy.max_abs, 1e-2);  // the force did work
  std::printf("[ measured ] sine force, 1e4 steps: worst |dE - W|/E0 %.2e (energy moved %.2f E0)\n",
              rec.worst_balance / E0, r.energy.max_abs);
}

// (d) A particle on each surface with gravity, 1e4 steps at dt = 1e-3: energy
// to 1e-12 and the constraint to 1e-13; the torus through the Gonzalez
// discrete gradient.
struct SurfaceScene {
  std::string label;
  std::shared_ptr<const Surface> surface;
  Vector3 x0, v0;  // x0 on the surface, v0 tangent to it
  bool spring_to_world = false;
};

TEST(SurfacePhysics, ParticleOnEverySurfaceKeepsEnergyAndConstraint) {
  const double g = 9.81;
  std::vector<SurfaceScene> scenes;
  {
    const double th = 2.4;  // below the equator of the unit sphere
    scenes.push_back({"sphere", std::make_shared<Quadric>(Quadric::sphere(Vector3::Zero(), 1.0)),
                      Vector3(std::sin(th), 0, std::cos(th)), Vector3(0, 1.2, 0)});
  }
  {
    const Vector3 axes(1.2, 0.8, 1.0);
    const double th = 2.5;
    const Vector3 x0(axes.x() * std::sin(th), 0, axes.z() * std::cos(th));
    // Tangent: along y, and along the meridian d/dth.
    const Vector3 v0 =
        Vector3(0, 0.9, 0) + 0.3 * Vector3(axes.x() * std::cos(th), 0, -axes.z() * std::sin(th));
    scenes.push_back({"ellipsoid",
                      std::make_shared<Quadric>(Quadric::ellipsoid(Vector3::Zero(), axes)), x0,
                      v0});
  }
  {
    const Vector3 n = Vector3(0.3, 0.1, 1.0).normalized();
    const Vector3 t1 = n.cross(Vector3::UnitY()).normalized(), t2 = n.cross(t1);
    scenes.push_back({"plane", std::make_shared<Quadric>(Quadric::plane(Vector3(0, 0, -0.5), n)),
                      Vector3(0, 0, -0.5) + 0.4 * t1, 0.7 * t2 + 0.2 * t1, true});
  }
  {
    const double th = 0.6;  // from the bottom of a horizontal cylinder along y
    scenes.push_back(
        {"cylinder",
         std::make_shared<Quadric>(Quadric::cylinder(Vector3::Zero(), Vector3::UnitY(), 1.0)),
         Vector3(std::sin(th), 0, -std::cos(th)),
         Vector3(0.5 * std::cos(th), 0.3, 0.5 * std::sin(th))});
  }
  scenes.push_back({"torus", std::make_shared<Torus>(Vector3::Zero(), Vector3::UnitZ(), 1.0, 0.4),
                    Vector3(1.4, 0, 0), Vector3(0, 1.0, 0.5)});
  {
    // Inside the quartic superellipsoid, below its equator: x0 on the surface
    // along a direction u, v0 made tangent.
    auto s = superellipsoid(Vector3::Zero());
    const Vector3 u = Vector3(0.5, 0.2, -0.8).normalized();
    double t = 1.0;  // F(t u) = 0 by Newton
    for (int k = 0; k < 50; ++k) t -= s->value(t * u) / s->gradient(t * u).dot(u);
    const Vector3 x0 = t * u, n = s->gradient(x0).normalized();
    const Vector3 v = Vector3(0.2, 0.9, 0.1);
    scenes.push_back({"polynomial", s, x0, v - v.dot(n) * n});
  }

  for (const SurfaceScene& sc : scenes) {
    System sys;
    auto& p = sys.emplace_body<Particle>("p", 1.0);
    sys.add_constraint(std::make_unique<PointOnSurface>("on", p, Vector3::Zero(), sc.surface));
    sys.add_potential(
        std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -g)));
    if (sc.spring_to_world)
      sys.add_potential(std::make_unique<LinearSpring>(
          "spring", PointPair("spring", {nullptr, Vector3(0, 0, 1.0)}, {&p, Vector3::Zero()}), 15.0,
          0.8));
    sys.finalize();
    InitialState init;
    init.state.q = sc.x0;
    init.state.v = sc.v0;
    make_consistent(sys, init, InconsistentPolicy::Refuse, 1e-12);
    // Energy scale: m g times the size of the scene, plus the kinetic energy.
    const double Es = 1.0 * g * 1.0 + 0.5 * sc.v0.squaredNorm();
    const RunSummary r = run(sys, init.state, 1e-3, 10000, Es);
    ASSERT_TRUE(r.completed) << sc.label << ": " << (r.failure ? r.failure->reason : "");
    EXPECT_LT(r.energy.max_abs, 1e-12) << sc.label;
    EXPECT_LT(r.position.max_abs, 1e-13) << sc.label;
    EXPECT_LE(r.newton_iterations_max, 6) << sc.label;
    std::printf(
        "[ measured ] particle on %-9s 1e4 steps: max |dE|/E_s %.2e, max |g| %.2e, Newton max "
        "%d, max |G v| %.2e\n",
        sc.label.c_str(), r.energy.max_abs, r.position.max_abs, r.newton_iterations_max,
        r.velocity.max_abs);
  }
}

// Without the discrete gradient (the midpoint gradient of the torus row) the
// energy is not kept: the Gonzalez correction is what makes the torus exact.
class MidpointTorusRow final : public Constraint {
 public:
  MidpointTorusRow(const Body& b, std::shared_ptr<const Surface> s)
      : Constraint("on", {&b}), inner_("on", b, Vector3::Zero(), std::move(s)) {}
  std::string_view type() const override { return "test_midpoint_row"; }
  int rows() const override { return 1; }
  void evaluate(const VectorView& q, double t, VectorOut g) const override {
    inner_.evaluate(q, t, g);
  }
  void jacobian(const VectorView& q, double t, MatrixOut G) const override {
    inner_.jacobian(q, t, G);
  }
  void hessian_contract(const VectorView& q, double t, const VectorView& mu,
                        MatrixOut H) const override {
    inner_.hessian_contract(q, t, mu, H);
  }
  bool is_quadratic() const override { return true; }  // a lie: uses the midpoint defaults

 private:
  PointOnSurface inner_;
};

TEST(SurfacePhysics, TorusNeedsTheDiscreteGradient) {
  System sys;
  auto& p = sys.emplace_body<Particle>("p", 1.0);
  sys.add_constraint(std::make_unique<MidpointTorusRow>(
      p, std::make_shared<Torus>(Vector3::Zero(), Vector3::UnitZ(), 1.0, 0.4)));
  sys.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p}, Vector3(0, 0, -9.81)));
  sys.finalize();
  State s0;
  s0.q = Vector3(1.4, 0, 0);
  s0.v = Vector3(0, 1.0, 0.5);
  const RunSummary r = run(sys, s0, 1e-3, 10000, 9.81 + 0.625);
  ASSERT_TRUE(r.completed);
  EXPECT_GT(r.energy.max_abs, 1e-9);
  std::printf("[ measured ] torus with the midpoint gradient instead: max |dE|/E_s %.2e\n",
              r.energy.max_abs);
}

// ====================================================================== YAML

const char* const kTwoParticles =
    "bodies:\n"  // 1
    "  - {name: a, type: particle, mass: 1.0, position: [0.1, -0.2, 0.05], velocity: [0.3, 0.8, "
    "-0.1]}\n"  // 2
    "  - {name: b, type: particle, mass: 2.0, position: [1.3, 0.1, 0.2], velocity: [-0.2, -0.4, "
    "0.35]}\n"     // 3
    "effects:\n";  // 4

Model load(const std::string& effects) {
  return load_yaml_model_from_string(std::string(kTwoParticles) + effects, "test.yaml",
                                     effect_registry());
}

std::string error_of(const std::string& effects) {
  return testing::error_of(std::string(kTwoParticles) + effects, effect_registry());
}

TEST(EffectsYaml, SpringAndDamperBuildAndRun) {
  const Model m = load(
      "  - type: spring\n"
      "    bodies: [a, b]\n"
      "    stiffness: 50\n"
      "    rest_length: 1.0\n"
      "  - type: damper\n"
      "    bodies: [a, b]\n"
      "    point_A: [0, 0, 0]\n"
      "    damping: 0.6\n");
  ASSERT_EQ(m.system.potentials().size(), 1u);
  ASSERT_EQ(m.system.forces().size(), 1u);
  const auto& spring = dynamic_cast<const LinearSpring&>(*m.system.potentials()[0]);
  EXPECT_EQ(spring.name(), "spring");
  EXPECT_EQ(spring.stiffness(), 50.0);
  EXPECT_EQ(spring.rest_length(), 1.0);
  EXPECT_EQ(dynamic_cast<const LinearDamper&>(*m.system.forces()[0]).damping(), 0.6);
  // The same motion as the code-built damped oscillator.
  StepRecorder rec(m.system);
  const double E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
  const RunSummary r = run(m.system, m.initial.state, 1e-3, 2000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(rec.worst_balance / E0, 1e-12);
  EXPECT_LE(rec.max_increase, 0.0);
}

// One entry, two components: `damping` on a spring adds a damper between the
// same points, named NAME.damping; the motion is the separate entries' one.
TEST(EffectsYaml, SpringWithDampingIsASpringAndADamper) {
  const Model m = load(
      "  - {name: s, type: spring, bodies: [a, b], stiffness: 50, rest_length: 1.0, damping: "
      "0.6}\n");
  ASSERT_EQ(m.system.potentials().size(), 1u);
  ASSERT_EQ(m.system.forces().size(), 1u);
  EXPECT_EQ(m.system.forces()[0]->name(), "s.damping");
  EXPECT_EQ(dynamic_cast<const LinearDamper&>(*m.system.forces()[0]).damping(), 0.6);
  StepRecorder rec(m.system);
  const double E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
  const RunSummary r = run(m.system, m.initial.state, 1e-3, 2000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(rec.worst_balance / E0, 1e-12);
  EXPECT_LE(rec.max_increase, 0.0);
  EXPECT_LT(rec.total_work, -1e-3 * E0);
}

TEST(EffectsYaml, SpringWithZeroDampingHasNoDamper) {
  const Model m = load(
      "  - {name: s, type: spring, bodies: [a, b], stiffness: 50, rest_length: 1.0, damping: 0}\n");
  EXPECT_EQ(m.system.potentials().size(), 1u);
  EXPECT_TRUE(m.system.forces().empty());
}

// Without rest_length, a spring between rigid bodies (or the world) rests at
// its initial length, which the file's poses give.
TEST(EffectsYaml, SpringRestLengthDefaultsToTheInitialLength) {
  const Model m = load_yaml_model_from_string(
      "bodies:\n"
      "  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1},\n"
      "     position: [1, 2, 0], orientation: {rpy: [0, 0, 1.5707963267948966]}}\n"
      "effects:\n"
      "  - {type: spring, bodies: [world, r], point_A: [0, 0, 3], point_B: [0.5, 0, 0], "
      "stiffness: 10}\n",
      "rest.yaml", effect_registry());
  const auto& spring = dynamic_cast<const LinearSpring&>(*m.system.potentials()[0]);
  // point_B in world: (1, 2, 0) + Rz(90 deg) (0.5, 0, 0) = (1, 2.5, 0).
  EXPECT_NEAR(spring.rest_length(), std::sqrt(1.0 + 6.25 + 9.0), 1e-15);
  EXPECT_NEAR(m.system.potential_energy(m.initial.state.q), 0.0, 1e-28);
}

TEST(EffectsYaml, SpringToTheWorld) {
  const Model m = load(
      "  - type: spring\n"
      "    bodies: [world, b]\n"
      "    point_A: [0, 0, 2]\n"
      "    stiffness: 10\n"
      "    rest_length: 0.5\n");
  const auto& spring = dynamic_cast<const LinearSpring&>(*m.system.potentials()[0]);
  ASSERT_EQ(spring.bodies().size(), 1u);
  EXPECT_EQ(spring.bodies()[0]->name(), "b");
  const double l = (Vector3(1.3, 0.1, 0.2) - Vector3(0, 0, 2)).norm();
  EXPECT_NEAR(spring.energy(m.initial.state.q.tail(3)), 5.0 * (l - 0.5) * (l - 0.5), 1e-14);
}

TEST(EffectsYaml, ForceValueForms) {
  const Model m = load(
      "  - name: constant\n"
      "    type: force\n"
      "    body: a\n"
      "    value: [1, -2, 3]\n"
      "  - name: per_component\n"
      "    type: force\n"
      "    body: a\n"
      "    value: [0, {function: sine, amplitude: 2, frequency: 0.5, phase: 0.1, offset: 1},\n"
      "            {function: table, times: [0, 1, 2], values: [0, 4, 2]}]\n"
      "  - name: vector\n"
      "    type: force\n"
      "    body: b\n"
      "    value: {function: ramp, slope: [1, 0, -2], start: 0.5, saturation: [2, 0, -1]}\n"
      "  - name: vector_sine\n"
      "    type: force\n"
      "    body: b\n"
      "    value: {function: sine, amplitude: [0, 0, 3], frequency: 2}\n");
  ASSERT_EQ(m.system.forces().size(), 4u);
  auto f = [&](std::size_t i) -> const AppliedForce& {
    return dynamic_cast<const AppliedForce&>(*m.system.forces()[i]);
  };
  const double t = 1.25;
  EXPECT_EQ(f(0).force(t), Vector3(1, -2, 3));
  EXPECT_NEAR(f(1).force(t).y(), 1 + 2 * std::sin(2 * std::numbers::pi * 0.5 * t + 0.1), 1e-15);
  EXPECT_DOUBLE_EQ(f(1).force(t).z(), 3.5);
  EXPECT_EQ(f(2).force(t), Vector3(0.75, 0, -1));
  EXPECT_EQ(f(2).force(9.0), Vector3(2, 0, -1));
  EXPECT_NEAR(f(3).force(t).z(), 3 * std::sin(2 * std::numbers::pi * 2 * t), 1e-14);
}

// A body type with orientation for the YAML path of `torque`: the test
// double above, registered in this test's registry.
ComponentRegistry registry_with_director() {
  ComponentRegistry r = effect_registry();
  ComponentType director;
  director.build_body = [](YamlMap& node, const std::string& name, const BuildContext&) {
    BuiltBody out;
    out.body = std::make_unique<TestDirectorBody>(name, node.required("mass").positive_number(),
                                                  Vector3(0.1, 0.2, 0.25));
    out.position = director_coordinates(node.required("position").vector3(), Matrix3::Identity());
    out.velocity = Vector::Zero(12);
    out.position_free.resize(12);
    out.velocity_free.resize(12);
    return out;
  };
  r.add(ComponentKind::Body, "test_director", std::move(director));
  return r;
}

TEST(EffectsYaml, TorqueOnABodyWithOrientation) {
  const std::string text =
      "bodies:\n"
      "  - {name: r, type: test_director, mass: 2.0, position: [0, 0, 1]}\n"
      "effects:\n"
      "  - type: torque\n"
      "    body: r\n"
      "    value: [0, 0, {function: constant, value: 0.8}]\n";
  const Model m = load_yaml_model_from_string(text, "torque.yaml", registry_with_director());
  const auto& torque = dynamic_cast<const AppliedTorque&>(*m.system.forces()[0]);
  EXPECT_EQ(torque.torque(0.3), Vector3(0, 0, 0.8));
  Vector Q(12);
  torque.evaluate(m.initial.state.q, Vector::Zero(12), 0.0, Q);
  // tau x e1 / 2 = (0, 0.4, 0), tau x e2 / 2 = (-0.4, 0, 0).
  EXPECT_LT((Q.segment<3>(3) - Vector3(0, 0.4, 0)).norm(), 1e-15);
  EXPECT_LT((Q.segment<3>(6) - Vector3(-0.4, 0, 0)).norm(), 1e-15);
}

TEST(EffectsYaml, ViscousDrag) {
  const Model m = load(
      "  - type: viscous_drag\n"
      "    body: a\n"
      "    coefficient: 0.3\n");
  Vector Q(3);
  m.system.forces()[0]->evaluate(Vector3::Zero(), Vector3(1, 2, 3), 0.0, Q);
  EXPECT_LT((Q - Vector3(-0.3, -0.6, -0.9)).norm(), 1e-15);
}

TEST(EffectsYaml, SurfacesBuildAndKeepTheParticleOnThem) {
  struct Entry {
    std::string surface, position, velocity;
  };
  const std::vector<Entry> entries = {
      {"{type: sphere, centre: [0, 0, 1], radius: 1.0}", "[0.6, 0.0, free]", "[0, 0.5, free]"},
      {"{type: ellipsoid, centre: [0, 0, 1], a: 1.2, b: 0.8, c: 1.0}", "[0.6, 0.0, free]",
       "[0, 0.5, free]"},
      {"{type: plane, point: [0, 0, -0.5], normal: [0.3, 0.1, 1]}", "[0.2, 0.1, free]",
       "[0.3, 0.5, free]"},
      {"{type: cylinder, point: [0, 0, 1], axis: [0, 1, 0], radius: 1.0}", "[0.5, 0.0, free]",
       "[0.0, 0.3, free]"},
      {"{type: torus, centre: [0, 0, 0.5], major_radius: 1.0, minor_radius: 0.4}",
       "[1.3, 0.0, free]", "[0, 1.0, free]"},
      {"{type: polynomial, centre: [0, 0, 1], terms: [{coefficient: 1, powers: [4, 0, 0]}, "
       "{coefficient: 1, powers: [0, 4, 0]}, {coefficient: 1, powers: [0, 0, 4]}, "
       "{coefficient: -1, powers: [0, 0, 0]}]}",
       "[0.6, 0.0, free]", "[0, 0.5, free]"},
  };
  for (const Entry& e : entries) {
    std::ostringstream text;
    text << "bodies:\n"
         << "  - {name: p, type: particle, mass: 1.0, position: " << e.position
         << ", velocity: " << e.velocity << "}\n"
         << "joints:\n"
         << "  - {name: on, type: point_on_surface, body: p, surface: " << e.surface << "}\n"
         << "effects:\n"
         << "  - type: gravity\n"
         << "    acceleration: [0, 0, -9.81]\n";
    // The free z is solved from the joint starting at z = 0, where dF/dz must
    // not vanish: so the closed surfaces are centred above it.
    const Model m = load_yaml_model_from_string(text.str(), "surface.yaml", effect_registry());
    const auto& joint = dynamic_cast<const PointOnSurface&>(*m.system.constraints()[0]);
    EXPECT_EQ(joint.is_quadratic(), e.surface.find("torus") == std::string::npos &&
                                        e.surface.find("polynomial") == std::string::npos)
        << e.surface;
    const RunSummary r = run(m.system, m.initial.state, 1e-3, 2000, 10.0);
    ASSERT_TRUE(r.completed) << e.surface;
    EXPECT_LT(r.energy.max_abs, 1e-12) << e.surface;
    EXPECT_LT(r.position.max_abs, 1e-13) << e.surface;
  }
}

// -------------------------------------------------------------- bad input

TEST(EffectsYaml, NegativeStiffness) {
  const std::string msg = error_of(
      "  - type: spring\n"        // 5
      "    bodies: [a, b]\n"      // 6
      "    stiffness: -5\n"       // 7
      "    rest_length: 1.0\n");  // 8
  EXPECT_THAT(msg, StartsWith("bad.yaml:7:16: effects[0].stiffness: must be >= 0 (N/m), got '-5'"));
}

TEST(EffectsYaml, TorqueOnAParticle) {
  const std::string msg = error_of(
      "  - type: torque\n"        // 5
      "    body: a\n"             // 6
      "    value: [0, 0, 1]\n");  // 7
  EXPECT_THAT(msg, StartsWith("bad.yaml:6:11: effects[0].body: body 'a' is a particle, which has "
                              "no orientation; a torque needs a rigid body"));
}

TEST(EffectsYaml, UnknownFunctionName) {
  const std::string msg = error_of(
      "  - type: force\n"                                                     // 5
      "    body: a\n"                                                         // 6
      "    value: {function: sinus, amplitude: [1, 0, 0], frequency: 1}\n");  // 7
  EXPECT_THAT(msg, StartsWith("bad.yaml:7:23: effects[0].value.function: 'sinus' is not one of"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'sine'?"));
}

TEST(EffectsYaml, TableWithNonIncreasingTimes) {
  const std::string msg = error_of(
      "  - type: force\n"                                                                    // 5
      "    body: a\n"                                                                        // 6
      "    value: [0, 0, {function: table, times: [0, 1, 1, 2], values: [0, 1, 2, 3]}]\n");  // 7
  EXPECT_THAT(msg, StartsWith("bad.yaml:7:51: effects[0].value[2].times[2]: times must be strictly "
                              "increasing, but 1 follows 1"));
}

TEST(EffectsYaml, OtherBadInputs) {
  EXPECT_THAT(error_of("  - {type: spring, bodies: [a, b], stiffness: 1}\n"),
              HasSubstr("effects[0].bodies: give 'rest_length': the initial length is known "
                        "only for rigid bodies and the world, and body 'a' is a particle"));
  EXPECT_THAT(error_of("  - {type: spring, bodies: [a, a], stiffness: 1, rest_length: 1}\n"),
              HasSubstr("effects[0].bodies: both ends are on body 'a'"));
  EXPECT_THAT(
      error_of("  - {type: spring, bodies: [world, world], stiffness: 1, rest_length: 1}\n"),
      HasSubstr("effects[0].bodies: both ends are 'world'"));
  EXPECT_THAT(error_of("  - {type: spring, bodies: [a], stiffness: 1, rest_length: 1}\n"),
              HasSubstr("effects[0].bodies: must have at least 2 entries"));
  EXPECT_THAT(error_of("  - {type: spring, bodies: [a, c], stiffness: 1, rest_length: 1}\n"),
              HasSubstr("effects[0].bodies[1]: unknown body 'c'"));
  EXPECT_THAT(error_of("  - {type: spring, bodies: [a, b], point_A: [1, 0, 0], stiffness: 1, "
                       "rest_length: 1}\n"),
              HasSubstr("effects[0].point_A: body 'a' is a particle and has no extent"));
  EXPECT_THAT(error_of("  - {type: damper, bodies: [a, b], damping: -1}\n"),
              HasSubstr("effects[0].damping: must be >= 0 (N s/m)"));
  EXPECT_THAT(error_of("  - {type: force, body: a, value: [1, 2]}\n"),
              HasSubstr("effects[0].value: expected a list of 3 entries"));
  EXPECT_THAT(error_of("  - {type: force, body: a, value: {function: sine, amplitude: [1, 0, 0], "
                       "frequency: -2}}\n"),
              HasSubstr("effects[0].value.frequency: must be >= 0 (Hz)"));
  EXPECT_THAT(error_of("  - {type: force, body: a, value: {function: ramp, slope: [1, 0, 0], "
                       "saturation: [-1, 0, 0]}}\n"),
              HasSubstr("effects[0].value.saturation: must be non-zero and have the sign"));
  EXPECT_THAT(error_of("  - {type: force, body: a, value: {function: table, times: [0, 1], "
                       "values: [[1, 0, 0]]}}\n"),
              HasSubstr("effects[0].value.values: needs one value per time: 2 times, 1 values"));
  EXPECT_THAT(
      error_of("  - {type: force, body: a, value: [0, {function: sine, amplitude: 1}, 0]}\n"),
      HasSubstr("effects[0].value[1].frequency: required field is missing"));
  EXPECT_THAT(error_of("  - {type: viscous_drag, body: a, coefficient: 1, extra: 2}\n"),
              HasSubstr("effects[0].extra: unknown key"));
  const std::string torus =
      "bodies:\n"
      "  - {name: p, type: particle, mass: 1.0, position: [1.3, 0, 0]}\n"
      "joints:\n"
      "  - {name: on, type: point_on_surface, body: p,\n"
      "     surface: {type: torus, major_radius: 1.0, minor_radius: 1.5}}\n";
  EXPECT_THAT(testing::error_of(torus, effect_registry()),
              StartsWith("bad.yaml:5:62: joints[0].surface.minor_radius: must be less than "
                         "major_radius 1"));
}

// ========================================================== no heap in a step

// Two particles, one on the torus and one on a sphere, with a spring, a
// damper, gravity, a table/sine/ramp force and drag: every kind of
// contribution to the step equations at once.
System every_effect_system() {
  System sys;
  auto& a = sys.emplace_body<Particle>("a", 1.0);
  auto& b = sys.emplace_body<Particle>("b", 2.0);
  const Attachment A{&a, Vector3::Zero()}, B{&b, Vector3::Zero()};
  sys.add_constraint(std::make_unique<PointOnSurface>(
      "on", a, Vector3::Zero(),
      std::make_shared<Torus>(Vector3::Zero(), Vector3::UnitZ(), 1.0, 0.4)));
  sys.add_constraint(std::make_unique<PointOnSurface>(
      "on2", b, Vector3::Zero(),
      std::make_shared<Quadric>(Quadric::sphere(Vector3(2, 0, 0), 0.5))));
  sys.add_potential(std::make_unique<LinearSpring>("spring", PointPair("spring", A, B), 5.0, 0.8));
  sys.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&a, &b}, Vector3(0, 0, -9.81)));
  sys.add_force(std::make_unique<LinearDamper>("damper", PointPair("damper", A, B), 0.2));
  sys.add_force(std::make_unique<AppliedForce>(
      "push", b, Vector3::Zero(),
      TimeFunction3{TimeFunction(TimeFunction::Table{{0.0, 0.1, 0.2}, {0.0, 1.0, 0.5}}),
                    TimeFunction(TimeFunction::Sine{1.0, 2.0, 0.0, 0.0}),
                    TimeFunction(TimeFunction::Ramp{1.0, 0.0, 2.0})}));
  sys.add_force(std::make_unique<ViscousDrag>("drag", a, Vector3::Zero(), 0.1));
  sys.finalize();
  return sys;
}

State every_effect_initial_state() {
  State s0;
  s0.q.resize(6);
  s0.q << 1.4, 0, 0, 2.5, 0, 0;
  s0.v.resize(6);
  s0.v << 0, 1, 0.5, 0, 0.3, 0.1;
  return s0;
}

// The assembled Newton matrix is the derivative of the step residual.
TEST(EffectsStep, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(51);
  const System sys = every_effect_system();
  HamiltonScheme scheme(sys, HamiltonOptions{});
  State s1 = every_effect_initial_state();
  s1.t = 0.05;
  scheme.initialize(s1);
  const double h = 0.01;
  Vector y(8);
  y.head(6) = h * s1.v + random_vector(rng, 6, 1e-3);
  y.tail(2) = random_vector(rng, 2, 0.3 * h * h);
  EXPECT_LT(testing::step_jacobian_error(scheme, s1, h, y, 1e-8), 1e-7);
}

// And the scheme's energy balance holds for all of them together.
TEST(EffectsStep, EnergyBalanceWithEveryEffect) {
  const System sys = every_effect_system();
  StepRecorder rec(sys);
  const State s0 = every_effect_initial_state();
  const double E0 = std::abs(sys.energy(s0.q, s0.v));
  const RunSummary r = run(sys, s0, 1e-3, 5000, E0, &rec);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(rec.worst_balance / E0, 1e-12);
  EXPECT_LT(r.position.max_abs, 1e-13);
  std::printf(
      "[ measured ] every effect + torus + sphere, 5e3 steps: worst |dE - W|/E0 %.2e, "
      "max |g| %.2e\n",
      rec.worst_balance / E0, r.position.max_abs);
}

TEST(EffectsNoAllocation, StepsWithEveryEffectAndTheTorus) {
  if (!kCountingMalloc) GTEST_SKIP() << "sanitizer build intercepts malloc";
  const System sys = every_effect_system();
  const State s0 = every_effect_initial_state();
  HamiltonScheme scheme(sys, HamiltonOptions{});
  scheme.initialize(s0);
  ASSERT_TRUE(scheme.advance(1e-3).ok());
  const long before = g_allocations.load();
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(scheme.advance(1e-3).ok());
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace hamilton
