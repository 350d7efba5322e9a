// Elements on joint coordinates: the scalar joint coordinate (angle,
// displacement) with its discrete gradient, joint springs, joint dampers and
// the coupler (mimic). Finite-difference checks of every derivative at random
// configurations, the discrete-gradient identities, and physics: energy
// exact with springs and couplers, per-step loss equal to the damper's work,
// a spring wound through its cusp, a gear pair against its analytic motion.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bodies/rigid_body.hpp"
#include "effects/applied_torque.hpp"
#include "effects/gravity.hpp"
#include "effects/joint_damper.hpp"
#include "effects/joint_spring.hpp"
#include "effects/prescribed_motion.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/simulator.hpp"
#include "joints/cylindrical_joint.hpp"
#include "joints/in_plane_revolute_joint.hpp"
#include "joints/joint_coupler.hpp"
#include "joints/planar_joint.hpp"
#include "joints/prismatic_joint.hpp"
#include "joints/revolute_joint.hpp"
#include "joints/spherical_joint.hpp"
#include "model/yaml_loader.hpp"
#include "support/energy_balance.hpp"
#include "support/finite_differences.hpp"
#include "support/model_texts.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

constexpr double kPi = std::numbers::pi;

Matrix3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

std::unique_ptr<RigidBody> random_body(const std::string& name, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 1.5);
  const Matrix3 Q = random_rotation(rng);
  const Vector3 e(u(rng), u(rng), u(rng));
  const Matrix3 E = Q * e.asDiagonal() * Q.transpose();
  return std::make_unique<RigidBody>(name, u(rng), random_vector(rng, 3, 0.5),
                                     E.trace() * Matrix3::Identity() - E);
}

using Factory = std::function<std::unique_ptr<FrameJoint>(const Body*, const FramePlacement&,
                                                          const Body*, const FramePlacement&)>;
template <class J>
Factory make() {
  return [](const Body* a, const FramePlacement& fa, const Body* b, const FramePlacement& fb) {
    return std::make_unique<J>("j", a, fa, b, fb);
  };
}

struct Kind {
  const char* name;
  Factory factory;
};
std::vector<Kind> kinds() {
  return {{"revolute", make<RevoluteJoint>()},
          {"in_plane_revolute", make<InPlaneRevolute>()},
          {"prismatic", make<PrismaticJoint>()},
          {"cylindrical", make<CylindricalJoint>()},
          {"planar", make<PlanarJoint>()}};
}

// Two random bodies (or one and the world) with random frames, a joint of
// `kind` between them and local coordinates near (not on) the director
// manifold: every derivative is checked off the manifold, as Newton sees it.
struct Case {
  std::unique_ptr<RigidBody> A, B;
  std::unique_ptr<FrameJoint> joint;
  Index n = 0;
};
Case make_case(const Kind& kind, int sides, std::mt19937& rng) {
  Case c;
  if (sides != 1) c.A = random_body("A", rng);
  if (sides != 2) c.B = random_body("B", rng);
  const FramePlacement fa{random_vector(rng, 3, 0.5), random_rotation(rng)};
  const FramePlacement fb{random_vector(rng, 3, 0.5), random_rotation(rng)};
  c.joint = kind.factory(c.A.get(), fa, c.B.get(), fb);
  c.n = (c.A ? 12 : 0) + (c.B ? 12 : 0);
  return c;
}
Vector random_q(const Case& c, std::mt19937& rng) {
  Vector q(c.n);
  Index at = 0;
  for (const RigidBody* b : {c.A.get(), c.B.get()}) {
    if (!b) continue;
    q.segment(at, 12) = b->coordinates(Pose{random_vector(rng, 3, 1.0), random_rotation(rng)}) +
                        random_vector(rng, 12, 1e-2);
    at += 12;
  }
  return q;
}

// ============================================ scalar joint coordinates

TEST(ScalarJointCoordinate, DerivativesDiscreteGradientAndAgreementWithTheJoint) {
  std::mt19937 rng(7);
  for (const Kind& kind : kinds())
    for (int sides = 0; sides < 3; ++sides)
      for (int trial = 0; trial < 4; ++trial) {
        Case c = make_case(kind, sides, rng);
        for (int i = 0; i < c.joint->joint_coordinate_count(); ++i) {
          const std::string label = std::string(kind.name) + "." +
                                    c.joint->joint_coordinate_name(i) + " sides " +
                                    std::to_string(sides);
          const ScalarJointCoordinate theta(*c.joint, i);
          const Vector q1 = random_q(c, rng), v = random_vector(rng, c.n);
          // Value and rate are the joint's own output.
          Vector pos(c.joint->joint_coordinate_count()), rate(pos.size());
          c.joint->joint_coordinates(q1, v, pos, rate);
          EXPECT_NEAR(theta.value(q1), pos[i], 1e-14) << label;
          EXPECT_NEAR(theta.rate(q1, v), rate[i], 1e-12 * (1 + std::abs(rate[i]))) << label;
          // Gradient and Hessian.
          auto value = [&](const Vector& x) { return Vector::Constant(1, theta.value(x)); };
          auto grad = [&](const Vector& x) {
            Vector g(c.n);
            theta.gradient(x, g);
            return g;
          };
          EXPECT_LT(relative_error(grad(q1).transpose(), numeric_jacobian(value, q1, 1)), 1e-8)
              << label;
          Matrix H = Matrix::Zero(c.n, c.n);
          theta.add_hessian(q1, 1.0, H);
          EXPECT_LT(relative_error(H, numeric_jacobian(grad, q1, c.n)), 1e-7) << label;
          // Discrete gradient: exact identity for large, small and tiny steps.
          for (double step : {0.3, 1e-3, 1e-7}) {
            const Vector q2 = q1 + random_vector(rng, c.n, step);
            Vector Gd(c.n);
            theta.discrete_gradient(q1, q2, Gd);
            const double inc = theta.increment(q1, q2);
            EXPECT_NEAR(Gd.dot(q2 - q1), inc, 2e-15 * (1 + std::abs(inc))) << label << " " << step;
            const double diff = theta.value(q2) - theta.value(q1);
            EXPECT_NEAR(theta.is_angle() ? std::remainder(diff - inc, 2 * kPi) : diff - inc, 0.0,
                        1e-14)
                << label;
            auto dg = [&](const Vector& x) {
              Vector g(c.n);
              theta.discrete_gradient(q1, x, g);
              return g;
            };
            if (step > 1e-6) {
              Matrix D = Matrix::Zero(c.n, c.n);
              theta.add_discrete_gradient_derivative(q1, q2, 1.0, D);
              // The Gonzalez correction is a difference of nearly equal terms:
              // differencing it again leaves ~1e-16 / |dq|^3 of noise.
              EXPECT_LT(relative_error(D, numeric_jacobian(dg, q2, c.n, 1e-7)),
                        step > 0.1 ? 1e-6 : 1e-4)
                  << label << " step " << step;
              // The same times a tangent without the matrix.
              Matrix X(c.n, 3), Y = Matrix::Ones(c.n, 3);
              for (int j = 0; j < 3; ++j) X.col(j) = random_vector(rng, c.n);
              theta.add_discrete_gradient_derivative_times(q1, q2, -0.8, X, Y);
              const Matrix expected = Matrix::Ones(c.n, 3) - 0.8 * D * X;
              EXPECT_LE((Y - expected).cwiseAbs().maxCoeff(),
                        1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()))
                  << label << " step " << step << ": times X";
            }
          }
        }
      }
}

TEST(ScalarJointCoordinate, RefusesJointsWithoutOne) {
  std::mt19937 rng(3);
  auto A = random_body("A", rng);
  const SphericalJoint s("ball", nullptr, FramePlacement{}, A.get(), FramePlacement{});
  try {
    ScalarJointCoordinate theta(s, 0);
    FAIL() << "accepted a spherical joint";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'ball' (spherical)"), std::string::npos)
        << e.what();
  }
  const RevoluteJoint r("hinge", nullptr, FramePlacement{}, A.get(), FramePlacement{});
  EXPECT_THROW(ScalarJointCoordinate(r, 1), ModelError);
}

// ============================================ element derivatives

// Spring, damper and coupler derivatives at random configurations.
TEST(JointElements, SpringGradientHessianAndDiscreteGradient) {
  std::mt19937 rng(11);
  for (const Kind& kind : kinds())
    for (int sides = 0; sides < 3; ++sides)
      for (int trial = 0; trial < 3; ++trial) {
        Case c = make_case(kind, sides, rng);
        for (int i = 0; i < c.joint->joint_coordinate_count(); ++i) {
          const std::string label = std::string(kind.name) + " coordinate " + std::to_string(i);
          const JointSpring spring("spring", *c.joint, 3.7, 0.4, i);
          const Vector q1 = random_q(c, rng);
          auto V = [&](const Vector& x) { return Vector::Constant(1, spring.energy(x)); };
          auto dV = [&](const Vector& x) {
            Vector g(c.n);
            spring.gradient(x, g);
            return g;
          };
          EXPECT_LT(relative_error(dV(q1).transpose(), numeric_jacobian(V, q1, 1)), 1e-7) << label;
          Matrix H(c.n, c.n);
          spring.hessian(q1, H);
          EXPECT_LT(relative_error(H, numeric_jacobian(dV, q1, c.n)), 1e-6) << label;
          for (double step : {0.3, 1e-3}) {
            const Vector q2 = q1 + random_vector(rng, c.n, step);
            Vector d(c.n);
            spring.discrete_gradient(q1, q2, d);
            const double dE = spring.energy(q2) - spring.energy(q1);
            // Round-off bound of the identity: V(q) is evaluated to about
            // eps |dV| |q| (the coordinate's rounding times the spring's
            // force), which near rest is far above eps V.
            const double scale = spring.energy(q1) + spring.energy(q2) +
                                 d.cwiseAbs().dot(q1.cwiseAbs() + q2.cwiseAbs());
            EXPECT_NEAR(d.dot(q2 - q1), dE, 1e-14 * scale) << label;
            auto dd = [&](const Vector& x) {
              Vector g(c.n);
              spring.discrete_gradient(q1, x, g);
              return g;
            };
            Matrix D(c.n, c.n);
            spring.discrete_gradient_derivative(q1, q2, D);
            EXPECT_LT(relative_error(D, numeric_jacobian(dd, q2, c.n, 1e-7)),
                      step > 0.1 ? 1e-6 : 1e-4)
                << label;
          }
        }
      }
}

// A step through the cusp of a wound torsional spring (delta = +-pi) keeps
// the identity: the secant slope uses the unwrapped increment.
TEST(JointElements, SpringIdentityAcrossTheCusp) {
  auto wheel = std::make_unique<RigidBody>("wheel", 1.0, Vector3::Zero(),
                                           Vector3(0.1, 0.1, 0.15).asDiagonal().toDenseMatrix());
  const RevoluteJoint hinge("hinge", nullptr, FramePlacement{}, wheel.get(), FramePlacement{});
  const JointSpring spring("spring", hinge, 2.0, 0.5);
  for (double a1 : {0.5 + kPi - 0.05, 0.5 - kPi + 0.02}) {
    const double a2 = a1 + (a1 > 0 ? 0.1 : -0.07);  // crosses delta = +-pi
    const Vector q1 =
        wheel->coordinates(Pose{Vector3::Zero(), rotation_from_axis_angle(Vector3::UnitZ(), a1)});
    const Vector q2 =
        wheel->coordinates(Pose{Vector3::Zero(), rotation_from_axis_angle(Vector3::UnitZ(), a2)});
    EXPECT_GT(std::abs(spring.deflection(q2) - spring.deflection(q1)), kPi);  // it did cross
    Vector d(12);
    spring.discrete_gradient(q1, q2, d);
    EXPECT_NEAR(d.dot(q2 - q1), spring.energy(q2) - spring.energy(q1), 1e-14);
  }
}

TEST(JointElements, DamperJacobiansAndPower) {
  std::mt19937 rng(13);
  for (const Kind& kind : kinds())
    for (int sides = 0; sides < 3; ++sides) {
      Case c = make_case(kind, sides, rng);
      for (int i = 0; i < c.joint->joint_coordinate_count(); ++i) {
        const JointDamper damper("damper", *c.joint, 0.8, i);
        const Vector q = random_q(c, rng), v = random_vector(rng, c.n);
        auto Q_of_q = [&](const Vector& x) {
          Vector Q(c.n);
          damper.evaluate(x, v, 0.0, Q);
          return Q;
        };
        auto Q_of_v = [&](const Vector& x) {
          Vector Q(c.n);
          damper.evaluate(q, x, 0.0, Q);
          return Q;
        };
        Matrix Dq(c.n, c.n), Dv(c.n, c.n);
        damper.jacobians(q, v, 0.0, Dq, Dv);
        EXPECT_LT(relative_error(Dq, numeric_jacobian(Q_of_q, q, c.n)), 1e-7) << kind.name;
        EXPECT_LT(relative_error(Dv, numeric_jacobian(Q_of_v, v, c.n)), 1e-7) << kind.name;
        // The Jacobians times a tangent without the matrices: central
        // differences of Q along each column, in q and in v.
        Matrix X(c.n, 4);
        for (int j = 0; j < 4; ++j) X.col(j) = random_vector(rng, c.n);
        const double a = 0.6, b = -2.3, e = 1e-6;
        Matrix Y = Matrix::Zero(c.n, 4);
        ASSERT_TRUE(damper.has_jacobians_times());
        damper.add_jacobians_times(q, v, 0.0, a, b, X, Y);
        Matrix numeric(c.n, 4);
        for (int j = 0; j < 4; ++j) {
          Vector Qp(c.n), Qm(c.n), Vp(c.n), Vm(c.n);
          damper.evaluate(q + e * X.col(j), v, 0.0, Qp);
          damper.evaluate(q - e * X.col(j), v, 0.0, Qm);
          damper.evaluate(q, v + e * X.col(j), 0.0, Vp);
          damper.evaluate(q, v - e * X.col(j), 0.0, Vm);
          numeric.col(j) = (a * (Qp - Qm) + b * (Vp - Vm)) / (2 * e);
        }
        EXPECT_LT(relative_error(Y, numeric), 1e-7) << kind.name << ": (a dQ/dq + b dQ/dv) X";
        EXPECT_LE((Y - (a * Dq + b * Dv) * X).cwiseAbs().maxCoeff(),
                  1e-12 * (1.0 + Y.cwiseAbs().maxCoeff()))
            << kind.name << ": against jacobians()";
        // Power -c rate^2.
        const double rate = ScalarJointCoordinate(*c.joint, i).rate(q, v);
        EXPECT_NEAR(Q_of_q(q).dot(v), -0.8 * rate * rate, 1e-12 * (1 + rate * rate));
      }
    }
}

// Couplers between every pair of coordinate forms, the two joints sharing a
// body (a gripper) or not (four bodies): Jacobian, Hessian, discrete
// gradient identity and derivative, acceleration bias.
TEST(JointElements, CouplerDerivativesAndDiscreteGradient) {
  std::mt19937 rng(17);
  const std::vector<Kind> all = kinds();
  for (const Kind& kf : all)
    for (const Kind& kl : all)
      for (bool shared : {true, false}) {
        const std::string label = std::string(kf.name) + " <- " + kl.name +
                                  (shared ? " (shared body)" : " (four bodies)");
        auto A = random_body("A", rng), B = random_body("B", rng);
        auto C = random_body("C", rng), D = random_body("D", rng);
        auto fp = [&]() {
          return FramePlacement{random_vector(rng, 3, 0.5), random_rotation(rng)};
        };
        auto jf = kf.factory(A.get(), fp(), B.get(), fp());
        auto jl = kl.factory(shared ? A.get() : C.get(), fp(), D.get(), fp());
        const JointCoupler coupler("mimic", *jf, *jl, -1.7, 0.2);
        const Index n = coupler.local_size() > 0 ? coupler.local_size() : 0;
        ASSERT_EQ(coupler.bodies().size(), shared ? 3u : 4u);
        const Index nn = static_cast<Index>(12 * coupler.bodies().size());
        (void)n;
        Vector q1(nn);
        for (Index k = 0; k < nn / 12; ++k)
          q1.segment(12 * k, 12) =
              A->coordinates(Pose{random_vector(rng, 3, 1.0), random_rotation(rng)}) +
              random_vector(rng, 12, 1e-2);
        auto g = [&](const Vector& x) {
          Vector out(1);
          coupler.evaluate(x, 0.0, out);
          return out;
        };
        auto G = [&](const Vector& x) {
          Matrix out(1, nn);
          coupler.jacobian(x, 0.0, out);
          return out;
        };
        EXPECT_LT(relative_error(G(q1), numeric_jacobian(g, q1, 1)), 1e-7) << label;
        const Vector mu = Vector::Constant(1, 0.7);
        Matrix H(nn, nn);
        coupler.hessian_contract(q1, 0.0, mu, H);
        auto Gmu = [&](const Vector& x) { return Vector(0.7 * G(x).row(0).transpose()); };
        EXPECT_LT(relative_error(H, numeric_jacobian(Gmu, q1, nn)), 1e-6) << label;
        const Vector v = random_vector(rng, nn);
        Vector bias(1);
        coupler.acceleration_bias(q1, v, 0.0, bias);
        EXPECT_NEAR(bias[0], v.dot(H * v) / 0.7, 1e-10 * (1 + std::abs(bias[0]))) << label;
        const Vector q2 = q1 + random_vector(rng, nn, 0.05);
        Matrix Gd(1, nn);
        coupler.discrete_gradient(q1, q2, 0.0, Gd);
        // Gd . dq is the unwrapped change of g: the follower's increment
        // minus ratio times the leader's, on their joints' coordinates.
        auto part = [&](const Vector& x, bool follower) {
          Vector out(24);
          out.head(12) = x.head(12);
          out.tail(12) = x.segment(follower ? 12 : (shared ? 24 : 36), 12);
          if (!follower && !shared) out.head(12) = x.segment(24, 12);
          return out;
        };
        const double expected =
            ScalarJointCoordinate(*jf, 0).increment(part(q1, true), part(q2, true)) +
            1.7 * ScalarJointCoordinate(*jl, 0).increment(part(q1, false), part(q2, false));
        EXPECT_NEAR((Gd * (q2 - q1)).value(), expected, 1e-14 * (1 + std::abs(expected))) << label;
        // Without a wrap that is g(q2) - g(q1).
        const double dg = g(q2)[0] - g(q1)[0];
        if (std::abs(dg - expected) < 1.0) {
          EXPECT_NEAR(dg, expected, 1e-13) << label;
        }
        auto Gd_mu = [&](const Vector& x) {
          Matrix out(1, nn);
          coupler.discrete_gradient(q1, x, 0.0, out);
          return Vector(0.7 * out.row(0).transpose());
        };
        coupler.discrete_gradient_derivative(q1, q2, 0.0, mu, H);
        EXPECT_LT(relative_error(H, numeric_jacobian(Gd_mu, q2, nn, 1e-7)), 1e-6) << label;
        // Its product with a tangent without the matrix: against it, and
        // against differences of Gd^T mu along each column.
        ASSERT_TRUE(coupler.has_discrete_gradient_derivative_times());
        Matrix X(nn, 3), Y = Matrix::Zero(nn, 3), numeric(nn, 3);
        for (int j = 0; j < 3; ++j) {
          X.col(j) = random_vector(rng, nn);
          numeric.col(j) = (Gd_mu(q2 + 1e-7 * X.col(j)) - Gd_mu(q2 - 1e-7 * X.col(j))) / 2e-7;
        }
        coupler.add_discrete_gradient_derivative_times(q1, q2, 0.0, mu, X, Y);
        EXPECT_LE((Y - H * X).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + Y.cwiseAbs().maxCoeff()))
            << label << ": against H X";
        EXPECT_LT(relative_error(Y, numeric), 1e-6) << label << ": against differences";
        EXPECT_EQ(coupler.is_quadratic(), !ScalarJointCoordinate(*jf, 0).is_angle() &&
                                              !ScalarJointCoordinate(*jl, 0).is_angle());
      }
}

TEST(JointElements, BadInputIsRefusedWithNames) {
  std::mt19937 rng(5);
  auto A = random_body("A", rng);
  const RevoluteJoint hinge("hinge", nullptr, FramePlacement{}, A.get(), FramePlacement{});
  const SphericalJoint ball("ball", nullptr, FramePlacement{}, A.get(), FramePlacement{});
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { JointCoupler("m", hinge, hinge, 1.0, 0.0); }),
            "joint 'm' (coupler): the follower and the leader are the same coordinate "
            "'hinge.angle'");
  EXPECT_NE(message([&] {
              JointCoupler("m", hinge, ball, 1.0, 0.0);
            }).find("joint 'm' (coupler): joint 'ball' (spherical) has no"),
            std::string::npos);
  EXPECT_NE(message([&] {
              JointSpring("s", hinge, -1.0, 0.0);
            }).find("effect 's': stiffness must be finite and >= 0"),
            std::string::npos);
  EXPECT_NE(message([&] { JointDamper("d", ball, 1.0); }).find("effect 'd': joint 'ball'"),
            std::string::npos);
  EXPECT_THROW(JointCoupler("m", hinge, hinge, NAN, 0.0, 0, 0), ModelError);
}

// ================================================================ physics

constexpr double kG = 9.81;

using testing::Balance;

struct Scene {
  System system;
  State initial;
  double energy_scale = 1.0;
};

RunSummary run(const Scene& s, double dt, long steps, Balance& b) {
  HamiltonScheme scheme(s.system, HamiltonOptions{});
  RunOptions o;
  o.dt = dt;
  o.duration = dt * double(steps);
  o.energy_scale = s.energy_scale;
  return simulate(s.system, scheme, s.initial, o, &b);
}

// A slender rod (axis along body x, proximal end at the body origin).
RigidBody& add_rod(System& s, const std::string& name, double m, double L) {
  const double r = 0.001;
  return s.emplace_body<RigidBody>(
      name, m, Vector3(0.5 * L, 0, 0),
      Vector3(0.5 * m * r * r, m * L * L / 12, m * L * L / 12).asDiagonal().toDenseMatrix());
}
FramePlacement hinge_at(const Vector3& p) { return {p, frame_around_axis(Vector3(0, -1, 0))}; }

void append(Scene& s, const RigidBody& b, const Pose& X, const Vector3& v, const Vector3& w) {
  const Index n = s.initial.q.size();
  s.initial.q.conservativeResize(n + 12);
  s.initial.v.conservativeResize(n + 12);
  s.initial.q.tail(12) = b.coordinates(X);
  s.initial.v.tail(12) = b.rates(X, v, w);
}

void finish(Scene& s) {
  s.system.finalize();
  InitialState init;
  init.state = s.initial;
  make_consistent(s.system, init, InconsistentPolicy::Refuse);
  s.initial = init.state;
}

// S2's double pendulum with a torsional spring (and optionally a damper) on
// each hinge, released from 60 and 30 degrees.
Scene spring_pendulum(double damping) {
  Scene s;
  RigidBody& r1 = add_rod(s.system, "rod1", 1.0, 1.0);
  RigidBody& r2 = add_rod(s.system, "rod2", 1.0, 1.0);
  const double a1 = -kPi / 3, a2 = -kPi / 6;  // absolute angles from +x towards +z
  const Matrix3 R1 = rotation_from_axis_angle(Vector3::UnitY(), -a1);
  const Matrix3 R2 = rotation_from_axis_angle(Vector3::UnitY(), -a2);
  append(s, r1, Pose{Vector3::Zero(), R1}, Vector3::Zero(), Vector3::Zero());
  append(s, r2, Pose{R1.col(0), R2}, Vector3::Zero(), Vector3::Zero());
  auto& h1 = s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "hinge1", nullptr, hinge_at(Vector3::Zero()), &r1, hinge_at(Vector3::Zero())));
  auto& h2 = s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "hinge2", &r1, hinge_at(Vector3(1, 0, 0)), &r2, hinge_at(Vector3::Zero())));
  s.system.add_potential(std::make_unique<JointSpring>("spring1", h1, 20.0, 0.2));
  s.system.add_potential(std::make_unique<JointSpring>("spring2", h2, 8.0, -0.3));
  if (damping > 0) {
    s.system.add_force(std::make_unique<JointDamper>("damper1", h1, damping));
    s.system.add_force(std::make_unique<JointDamper>("damper2", h2, damping));
  }
  s.system.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&r1, &r2}, Vector3(0, 0, -kG)));
  finish(s);
  s.energy_scale = 2 * kG;
  return s;
}

TEST(JointPhysics, SpringDoublePendulumConservesEnergy) {
  const Scene s = spring_pendulum(0.0);
  Balance b;
  const RunSummary r = run(s, 1e-3, 10000, b);
  ASSERT_TRUE(r.completed) << (r.failure ? r.failure->reason : "");
  EXPECT_LT(r.energy.max_abs, 1e-11);
  EXPECT_LT(b.joint_max, 1e-12);
  EXPECT_LT(b.director_max, 1e-13);
  std::printf(
      "[ measured ] double pendulum with hinge springs, 1e4 steps dt 1e-3: max |dE|/E_s %.2e, "
      "joint rows %.2e, director rows %.2e, Newton %.2f solves/step\n",
      r.energy.max_abs, b.joint_max, b.director_max,
      double(r.newton_iterations_total) / double(r.steps));
}

TEST(JointPhysics, HingeDampersLoseExactlyTheirWork) {
  const Scene s = spring_pendulum(0.3);
  Balance b;
  const RunSummary r = run(s, 1e-3, 10000, b);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(b.worst_balance / s.energy_scale, 1e-12);
  EXPECT_LE(b.max_increase, 0.0);
  EXPECT_LT(b.total_work, -0.05 * s.energy_scale);
  std::printf(
      "[ measured ] damped hinges, 1e4 steps: worst |dE - W|/E_s %.2e, largest dE %.2e J, lost "
      "%.3f J\n",
      b.worst_balance / s.energy_scale, b.max_increase, -b.total_work);
}

// The assembled step Jacobian with springs, dampers and a coupler.
TEST(JointPhysics, StepJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(23);
  Scene s = spring_pendulum(0.3);
  HamiltonScheme scheme(s.system, HamiltonOptions{});
  scheme.initialize(s.initial);
  const double h = 0.01;
  const Index n = s.system.coordinate_count(), m = s.system.constraint_count();
  Vector y(n + m);
  y.head(n) = h * s.initial.v + random_vector(rng, n, 1e-3);
  y.tail(m) = random_vector(rng, m, 0.3 * h * h);
  EXPECT_LT(testing::step_jacobian_error(scheme, s.initial, h, y, 1e-8), 1e-6);
}

// A flywheel on a hinge with a weak torsional spring, spun fast enough to
// wind through the cusp (delta = +-pi) again and again: the energy stays
// exact across every crossing.
TEST(JointPhysics, WoundSpringThroughTheCuspKeepsEnergy) {
  Scene s;
  RigidBody& wheel = s.system.emplace_body<RigidBody>(
      "wheel", 2.0, Vector3::Zero(), Vector3(0.05, 0.05, 0.08).asDiagonal().toDenseMatrix());
  append(s, wheel, Pose{}, Vector3::Zero(), Vector3(0, 0, 4.0));
  auto& h = s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "hinge", nullptr, FramePlacement{}, &wheel, FramePlacement{}));
  const JointSpring* spring =
      &static_cast<JointSpring&>(s.system.add_potential(std::make_unique<JointSpring>(
          "spring", h, 0.02, 0.0)));  // k/2 pi^2 = 0.099 J < 0.8 J of spin
  finish(s);
  s.energy_scale = s.system.energy(s.initial.q, s.initial.v);
  Balance b;
  int crossings = 0;
  double last = 0.0;
  b.each = [&](const State& st) {
    const double d = spring->deflection(st.q.head(12));
    if (std::abs(d - last) > kPi) ++crossings;
    last = d;
  };
  const RunSummary r = run(s, 1e-3, 10000, b);
  ASSERT_TRUE(r.completed);
  EXPECT_GE(crossings, 5);
  EXPECT_LT(r.energy.max_abs, 1e-12);
  std::printf("[ measured ] wound spring, %d cusp crossings in 1e4 steps: max |dE|/E %.2e\n",
              crossings, r.energy.max_abs);
}

// A slider on a prismatic joint with an axial spring: the period is the
// midpoint rule's discrete period of the linear oscillator, exactly.
TEST(JointPhysics, PrismaticSpringPeriod) {
  const double m = 0.5, k = 30.0, h = 2e-3;
  Scene s;
  RigidBody& slider = s.system.emplace_body<RigidBody>(
      "slider", m, Vector3::Zero(), Vector3(0.01, 0.02, 0.025).asDiagonal().toDenseMatrix());
  const Matrix3 R = rotation_from_axis_angle(Vector3(1, 2, 3).normalized(), 0.7);  // tilted axis
  append(s, slider, Pose{R * Vector3(0, 0, 0.1), R}, Vector3::Zero(), Vector3::Zero());
  auto& p = s.system.add_constraint(std::make_unique<PrismaticJoint>(
      "slide", nullptr, FramePlacement{Vector3::Zero(), R}, &slider, FramePlacement{}));
  s.system.add_potential(std::make_unique<JointSpring>("spring", p, k, 0.0));
  finish(s);
  s.energy_scale = s.system.energy(s.initial.q, s.initial.v);
  const ScalarJointCoordinate x(p, 0);
  std::vector<double> crossings;
  double prev = 0.1, t_prev = 0.0;
  Balance b;
  b.each = [&](const State& st) {
    const double now = x.value(st.q.head(12));
    if (prev < 0 && now >= 0) crossings.push_back(t_prev + h * (-prev) / (now - prev));
    prev = now;
    t_prev = st.t;
  };
  const RunSummary r = run(s, h, 5000, b);
  ASSERT_TRUE(r.completed);
  ASSERT_GE(crossings.size(), 5u);
  const double omega = std::sqrt(k / m);
  const double measured = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  const double discrete = 2 * kPi * h / (2 * std::atan(omega * h / 2));
  EXPECT_NEAR(measured / discrete, 1.0, 1e-6);
  EXPECT_LT(r.energy.max_abs, 1e-12);
  std::printf("[ measured ] prismatic spring: period %.9f s, midpoint rule %.9f, exact %.9f\n",
              measured, discrete, 2 * kPi / omega);
}

// Two wheels on world hinges, geared by a coupler theta_a = -2 theta_b, a
// constant torque on b: theta_b(t) = alpha t^2 / 2 with
// alpha = tau / (I_b + r^2 I_a), the energy changes by the torque's work per
// step, and the coupler row holds to round-off.
TEST(JointPhysics, GearCouplerMatchesTheEffectiveInertia) {
  const double Ia = 0.3, Ib = 0.05, ratio = -2.0, tau = 0.4;
  Scene s;
  RigidBody& a = s.system.emplace_body<RigidBody>(
      "a", 1.0, Vector3::Zero(), Vector3(0.2, 0.2, Ia).asDiagonal().toDenseMatrix());
  RigidBody& b = s.system.emplace_body<RigidBody>(
      "b", 1.0, Vector3::Zero(), Vector3(0.03, 0.03, Ib).asDiagonal().toDenseMatrix());
  append(s, a, Pose{}, Vector3::Zero(), Vector3::Zero());
  append(s, b, Pose{Vector3(1, 0, 0), Matrix3::Identity()}, Vector3::Zero(), Vector3::Zero());
  auto& ha = s.system.add_constraint(
      std::make_unique<RevoluteJoint>("ha", nullptr, FramePlacement{}, &a, FramePlacement{}));
  auto& hb = s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "hb", nullptr, FramePlacement{Vector3(1, 0, 0), Matrix3::Identity()}, &b, FramePlacement{}));
  s.system.add_constraint(std::make_unique<JointCoupler>("gear", ha, hb, ratio, 0.0));
  s.system.add_force(
      std::make_unique<AppliedTorque>("motor", b,
                                      TimeFunction3{TimeFunction(TimeFunction::Constant{0.0}),
                                                    TimeFunction(TimeFunction::Constant{0.0}),
                                                    TimeFunction(TimeFunction::Constant{tau})}));
  finish(s);
  s.energy_scale = 1.0;
  Balance bal;
  const double dt = 1e-3;
  const RunSummary r = run(s, dt, 2000, bal);
  ASSERT_TRUE(r.completed) << (r.failure ? r.failure->reason : "");
  const double alpha = tau / (Ib + ratio * ratio * Ia), T = 2.0;
  // 0.64 rad at 2 s, no wrap; the scheme's error is second order in dt.
  const double unwrapped_b = ScalarJointCoordinate(hb, 0).value(bal.last.q.segment(12, 12));
  EXPECT_NEAR(unwrapped_b, 0.5 * alpha * T * T, 1e-6);
  EXPECT_LT(bal.joint_max, 1e-12);
  EXPECT_LT(bal.worst_balance, 1e-13);
  std::printf(
      "[ measured ] gear coupler: theta_b(2 s) error %.2e rad, coupler/joint rows %.2e, "
      "worst |dE - W| %.2e J\n",
      unwrapped_b - 0.5 * alpha * T * T, bal.joint_max, bal.worst_balance);
}

// A gripper: two fingers on prismatic joints of one palm, the second mimicking
// the first (URDF mimic), a spring on the leader, the palm swinging on a hinge
// under gravity: energy exact, mimic row to round-off.
TEST(JointPhysics, MimicGripperConservesEnergy) {
  Scene s;
  RigidBody& palm = add_rod(s.system, "palm", 1.0, 0.4);
  RigidBody& f1 = s.system.emplace_body<RigidBody>(
      "f1", 0.1, Vector3::Zero(), Vector3(1e-4, 2e-4, 2e-4).asDiagonal().toDenseMatrix());
  RigidBody& f2 = s.system.emplace_body<RigidBody>(
      "f2", 0.1, Vector3::Zero(), Vector3(1e-4, 2e-4, 2e-4).asDiagonal().toDenseMatrix());
  const Matrix3 I = Matrix3::Identity();
  append(s, palm, Pose{}, Vector3::Zero(), Vector3(0, -1.0, 0));
  const Vector3 w(0, -1.0, 0), p1(0.4, 0, 0.05), p2(0.4, 0, -0.05);
  append(s, f1, Pose{p1, I}, w.cross(p1), w);
  append(s, f2, Pose{p2, I}, w.cross(p2), w);
  s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "wrist", nullptr, hinge_at(Vector3::Zero()), &palm, hinge_at(Vector3::Zero())));
  auto& s1 = s.system.add_constraint(std::make_unique<PrismaticJoint>(
      "slide1", &palm, FramePlacement{Vector3(0.4, 0, 0.05), I}, &f1, FramePlacement{}));
  auto& s2 = s.system.add_constraint(std::make_unique<PrismaticJoint>(
      "slide2", &palm, FramePlacement{Vector3(0.4, 0, -0.05), I}, &f2, FramePlacement{}));
  s.system.add_constraint(std::make_unique<JointCoupler>("mimic", s2, s1, -1.0, 0.0));
  s.system.add_potential(std::make_unique<JointSpring>("grip", s1, 50.0, 0.02));
  s.system.add_potential(std::make_unique<Gravity>(
      "gravity", std::vector<const Body*>{&palm, &f1, &f2}, Vector3(0, 0, -kG)));
  finish(s);
  s.energy_scale = kG * 1.2 * 0.4;
  Balance b;
  const RunSummary r = run(s, 1e-3, 3000, b);
  ASSERT_TRUE(r.completed) << (r.failure ? r.failure->reason : "");
  EXPECT_LT(r.energy.max_abs, 1e-11);
  EXPECT_LT(b.joint_max, 1e-12);
  EXPECT_LT(b.director_max, 1e-13);
  std::printf(
      "[ measured ] mimic gripper, 3000 steps: max |dE|/E_s %.2e, joint rows %.2e, director rows "
      "%.2e\n",
      r.energy.max_abs, b.joint_max, b.director_max);
}

// ================================================================ prescribed motion

TEST(TimeFunctionDerivatives, MatchDifferenceQuotients) {
  const std::vector<TimeFunction> fs = {
      TimeFunction(TimeFunction::Constant{2.0}),
      TimeFunction(TimeFunction::Sine{0.7, 1.3, 0.4, 0.1}),
      TimeFunction(TimeFunction::Ramp{2.0, 0.5, 3.0}),
      TimeFunction(TimeFunction::Table{{0.0, 1.0, 2.5}, {0.0, 2.0, -1.0}})};
  const double e = 1e-5;
  for (std::size_t k = 0; k < fs.size(); ++k)
    for (double t : {0.2, 0.8, 1.7, 2.2, 3.1}) {  // away from kinks
      const TimeFunction& f = fs[k];
      EXPECT_NEAR(f.derivative(t), (f(t + e) - f(t - e)) / (2 * e), 1e-8) << k << " " << t;
      EXPECT_NEAR(f.second_derivative(t), (f.derivative(t + e) - f.derivative(t - e)) / (2 * e),
                  1e-5)
          << k << " " << t;
    }
}

TEST(PrescribedMotion, RowDerivativesTimeDerivativeAndDiscreteGradient) {
  std::mt19937 rng(29);
  for (const Kind& kind : kinds()) {
    Case c = make_case(kind, 0, rng);
    const PrescribedMotion drive("drive", *c.joint,
                                 TimeFunction(TimeFunction::Sine{0.8, 0.9, 0.3, 0.2}));
    const Vector q1 = random_q(c, rng);
    const double t = 0.37;
    auto g = [&](const Vector& x) {
      Vector out(1);
      drive.evaluate(x, t, out);
      return out;
    };
    Matrix G(1, c.n);
    drive.jacobian(q1, t, G);
    EXPECT_LT(relative_error(G, numeric_jacobian(g, q1, 1)), 1e-8) << kind.name;
    // dg/dt at fixed q.
    Vector gt(1), gp(1), gm(1);
    drive.time_derivative(q1, t, gt);
    drive.evaluate(q1, t + 1e-6, gp);
    drive.evaluate(q1, t - 1e-6, gm);
    EXPECT_NEAR(gt[0], (gp[0] - gm[0]) / 2e-6, 1e-7) << kind.name;
    // Along q(t) = q1 + v (t - t0), d2g/dt2 = bias (with zero acceleration).
    const Vector v = random_vector(rng, c.n);
    Vector bias(1);
    drive.acceleration_bias(q1, v, t, bias);
    auto along = [&](double dt) {
      Vector out(1);
      drive.evaluate(q1 + dt * v, t + dt, out);
      return out[0];
    };
    const double e = 1e-4;
    EXPECT_NEAR(bias[0], (along(e) - 2 * along(0) + along(-e)) / (e * e), 1e-5) << kind.name;
    const Vector q2 = q1 + random_vector(rng, c.n, 0.1);
    Matrix Gd(1, c.n);
    drive.discrete_gradient(q1, q2, t, Gd);
    const double inc = ScalarJointCoordinate(*c.joint, 0).increment(q1, q2);
    EXPECT_NEAR((Gd * (q2 - q1)).value(), inc, 1e-14 * (1 + std::abs(inc))) << kind.name;
  }
}

// S1's rod with its hinge driven through theta(t) = 0.4 + 0.6 sin(2 pi 0.7 t)
// (a joint to the world, hence a rheonomic row): the angle follows f at every
// step end to round-off, and the energy changes by exactly the actuator's
// work -lm (f(t2) - f(t1)).
TEST(PrescribedMotion, DrivenPendulumTracksAndItsEnergyChangesByTheActuatorWork) {
  Scene s;
  RigidBody& rod = add_rod(s.system, "rod", 1.0, 1.0);
  const TimeFunction f(TimeFunction::Sine{0.6, 0.7, 0.0, 0.4});
  const double w0 = 0.6 * 2 * kPi * 0.7;
  const Matrix3 R = rotation_from_axis_angle(Vector3::UnitY(), -0.4);
  append(s, rod, Pose{Vector3::Zero(), R}, Vector3::Zero(), Vector3(0, -w0, 0));
  auto& hinge = s.system.add_constraint(std::make_unique<RevoluteJoint>(
      "hinge", nullptr, hinge_at(Vector3::Zero()), &rod, hinge_at(Vector3::Zero())));
  s.system.add_constraint(std::make_unique<PrescribedMotion>("motor", hinge, f));
  s.system.add_potential(
      std::make_unique<Gravity>("gravity", std::vector<const Body*>{&rod}, Vector3(0, 0, -kG)));
  finish(s);
  const int row = s.system.row_offset(s.system.constraints().size() - 1);
  const ScalarJointCoordinate theta(hinge, 0);
  Balance b;
  double worst_track = 0.0, worst_balance = 0.0, total = 0.0;
  State last = s.initial;
  b.each = [&](const State& st) {
    worst_track = std::max(worst_track, std::abs(theta.value(st.q) - f(st.t)));
    const double dE = s.system.energy(st.q, st.v) - s.system.energy(last.q, last.v);
    const double work = -st.lambda[row] * (f(st.t) - f(last.t));
    worst_balance = std::max(worst_balance, std::abs(dE - work));
    total += std::abs(work);
    last = st;
  };
  const RunSummary r = run(s, 1e-3, 5000, b);
  ASSERT_TRUE(r.completed) << (r.failure ? r.failure->reason : "");
  EXPECT_LT(worst_track, 1e-13);
  EXPECT_LT(worst_balance, 1e-12 * kG);
  EXPECT_GT(total, 1.0);  // the motor did work
  std::printf(
      "[ measured ] driven pendulum, 5000 steps: |theta - f| %.2e rad, worst |dE - W_motor| "
      "%.2e J (motor moved %.2f J in all)\n",
      worst_track, worst_balance, total);
}

// ================================================================ YAML

const char* kYaml = R"(
bodies:
  - {name: a, type: rigid_body, mass: 1, inertia: {ixx: 0.2, iyy: 0.2, izz: 0.3}, position: [0, 0, 0]}
  - {name: b, type: rigid_body, mass: 1, inertia: {ixx: 0.03, iyy: 0.03, izz: 0.05},
     position: [1, 0, 0], angular_velocity: [0, 0, 2]}
  - {name: s, type: rigid_body, mass: 0.5, inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}, position: [0, 2, 0]}
joints:
  - {name: ha, type: revolute, bodies: [world, a], anchor: [0, 0, 0], axis: [0, 0, 1]}
  - {name: hb, type: revolute, bodies: [world, b], anchor: [1, 0, 0], axis: [0, 0, 1]}
  - {name: gear, type: coupler, follower: ha, leader: hb, ratio: -0.5}
  - {name: slide, type: prismatic, bodies: [world, s], anchor: [0, 2, 0], axis: [1, 0, 0]}
effects:
  - {name: twist, type: joint_spring, joint: hb, stiffness: 0.5, rest_position: 0.1}
  - {name: drag, type: joint_damper, joint: hb, damping: 0.01}
  - {name: axial, type: joint_spring, joint: slide, stiffness: 4}
  - {name: friction, type: joint_damper, joint: slide, damping: 0.02}
simulation: {dt: 0.001, duration: 1}
)";

TEST(JointYaml, CouplerSpringAndDamperBuildAndRun) {
  const Model model = load_yaml_model_from_string(kYaml, "joints.yaml");
  const System& sys = model.system;
  ASSERT_NE(sys.find_constraint("gear"), nullptr);
  EXPECT_EQ(sys.potentials().size(), 2u);
  EXPECT_EQ(sys.forces().size(), 2u);
  // The loader projected the initial rates onto the coupler, M-orthogonally:
  // minimizing I_a w_a^2 + I_b (w_b - 2)^2 with w_a = -w_b / 2 gives
  // w_b = 0.8, w_a = -0.4 rad/s.
  HamiltonScheme scheme(sys, HamiltonOptions{});
  Balance b;
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 1.0;
  const RunSummary r = simulate(sys, scheme, model.initial.state, o, &b);
  ASSERT_TRUE(r.completed);
  EXPECT_LE(b.max_increase, 0.0);
  EXPECT_LT(b.worst_balance, 1e-13);
  EXPECT_LT(b.joint_max, 1e-12);
  const Vector& q = model.initial.state.q;
  const Vector& v = model.initial.state.v;
  EXPECT_NEAR(RigidBody::angular_velocity(q.head(12), v.head(12))[2], -0.4, 1e-9);
  EXPECT_NEAR(RigidBody::angular_velocity(q.segment(12, 12), v.segment(12, 12))[2], 0.8, 1e-9);
}

// A prescribed hinge angle from a model file: the initial rate is projected
// to f'(0) and the angle follows f.
TEST(JointYaml, PrescribedMotion) {
  const Model model = load_yaml_model_from_string(testing::kDrivenHinge, "motor.yaml");
  const State& s0 = model.initial.state;
  EXPECT_NEAR(RigidBody::angular_velocity(s0.q, s0.v)[2], 0.5 * 2 * kPi, 1e-9);
  HamiltonScheme scheme(model.system, HamiltonOptions{});
  scheme.initialize(s0);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(scheme.advance(1e-3).ok());
  const RevoluteJoint& ha = static_cast<const RevoluteJoint&>(*model.system.find_constraint("ha"));
  const double t = scheme.state().t;
  EXPECT_NEAR(ScalarJointCoordinate(ha, 0).value(scheme.state().q), 0.5 * std::sin(2 * kPi * t),
              1e-13);
}

std::string error_of(const std::string& text) {
  try {
    load_yaml_model_from_string(text, "bad.yaml");
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(JointYaml, BadInputIsLocatedAndNamed) {
  const std::string head = R"(
bodies:
  - {name: a, type: rigid_body, mass: 1, inertia: {ixx: 0.2, iyy: 0.2, izz: 0.3}, position: [0, 0, 0]}
joints:
  - {name: ball, type: spherical, bodies: [world, a]}
  - {name: cyl, type: cylindrical, bodies: [world, a]}
)";
  EXPECT_EQ(error_of(head + "effects:\n  - {type: joint_spring, joint: hinge, stiffness: 1}\n"),
            "bad.yaml:8:33: effects[0].joint: unknown joint 'hinge' (joints listed before it: "
            "'ball', 'cyl')");
  EXPECT_EQ(
      error_of(head + "effects:\n  - {type: joint_damper, joint: ball, damping: 1}\n"),
      "bad.yaml:8:33: effects[0].joint: joint 'ball' (spherical) has no angle or displacement "
      "coordinate to act on; use a revolute, prismatic, cylindrical, planar or "
      "in_plane_revolute joint");
  EXPECT_EQ(error_of(head + "effects:\n  - {type: joint_damper, joint: cyl, damping: 1}\n"),
            "bad.yaml:8:33: effects[0].joint: joint 'cyl' (cylindrical) has 2 coordinates "
            "('displacement', "
            "'angle'); say which with 'coordinate'");
  EXPECT_NE(
      error_of(head + "  - {name: m, type: coupler, follower: cyl, follower_coordinate: angel, "
                      "leader: cyl, leader_coordinate: displacement}\n")
          .find("did you mean 'angle'"),
      std::string::npos);
  EXPECT_NE(error_of(head + "  - {name: m, type: coupler, follower: later, leader: cyl}\n")
                .find("unknown joint 'later'"),
            std::string::npos);
}

}  // namespace
}  // namespace hamilton
