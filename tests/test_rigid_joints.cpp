// The director rigid body and the standard joint library.
//
// 1. Joints that need axes refuse a particle (each joint type's derivatives,
//    discrete gradient, bias, claims and coordinates: tests/test_conformance.cpp).
// 2. The rigid body: mass matrix against the kinetic energy from the angular
//    velocity, point and direction maps, read-back, angular momentum, the
//    parallel-axis shift, and refused inertias naming the body.
// 3. Physics through simulate() with the endpoint HamiltonScheme on the
//    scenes of docs/theory.md built in code: S1, S2 (energy, constraints, second
//    order), S4 (closed loop, also in a rotated world), a heavy top
//    (precession) and a free T-handle (angular momentum, the flip).
// 4. With HAMILTON_MODELS_DIR defined (the test linked to hamilton_model):
//    the models/ files load to the same initial states, and bad input is
//    reported with its location.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bodies/particle.hpp"
#include "bodies/rigid_body.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/simulator.hpp"
#include "joints/cylindrical_joint.hpp"
#include "joints/distance_joint.hpp"
#include "joints/fixed_joint.hpp"
#include "joints/in_plane_revolute_joint.hpp"
#include "joints/planar_joint.hpp"
#include "joints/prismatic_joint.hpp"
#include "joints/revolute_joint.hpp"
#include "joints/spherical_joint.hpp"
#include "joints/universal_joint.hpp"

#if defined(HAMILTON_MODELS_DIR)
#include <fstream>
#include <sstream>

#include "model/component_registry.hpp"
#include "model/yaml_loader.hpp"
#include "support/model_texts.hpp"
#endif

#include "support/counting_malloc.hpp"
#include "support/finite_differences.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

constexpr double kG = 9.81;           // docs/theory.md, scenes
constexpr double kRodRadius = 0.001;  // docs/theory.md, scenes nominal rod radius
constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ helpers

Vector3 random3(std::mt19937& rng, double scale = 1.0) { return random_vector(rng, 3, scale); }

Matrix3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

Index rank_of(const Matrix& A) {
  Eigen::JacobiSVD<Matrix> svd(A);
  const Vector s = svd.singularValues();
  Index r = 0;
  for (Index i = 0; i < s.size(); ++i)
    if (s[i] > 1e-9 * s[0]) ++r;
  return r;
}

// Rigid transforms X = (p, R) for placing bodies and frames.
struct X {
  Vector3 p = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
};
Pose pose(const X& x) { return {x.p, x.R}; }

Matrix3 Ry(double a) { return rotation_from_axis_angle(Vector3::UnitY(), a); }

// A rigid body with a random but physical inertia: E = integral rho xi xi^T
// positive definite gives J = tr(E) I - E, which satisfies the triangle
// inequality strictly.
std::unique_ptr<RigidBody> random_body(const std::string& name, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 1.5);
  const Matrix3 Q = random_rotation(rng);
  const Vector3 e(u(rng), u(rng), u(rng));
  const Matrix3 E = Q * e.asDiagonal() * Q.transpose();
  const Matrix3 J = E.trace() * Matrix3::Identity() - E;
  return std::make_unique<RigidBody>(name, u(rng), random3(rng, 0.5), J);
}

// A frame joint whose conformance fixture has no particle case needs axes on
// both sides: loading it on a particle fails, naming the joint, its type and
// the body. (Derivatives, discrete gradients, biases, claims and joint
// coordinates of every joint type: the conformance suite,
// tests/test_conformance.cpp.)
TEST(Joints, JointsNeedingAxesRefuseAParticleAndSayWhy) {
  Particle p("ball", 1.0);
  const ComponentRegistry registry = ComponentRegistry::builtin();
  int refusing = 0;
  for (const ComponentType& type : registry.types()) {
    if (type.kind != ComponentKind::Joint || !type.conformance) continue;
    const auto& fields = type.fields;
    if (std::none_of(fields.begin(), fields.end(),
                     [](const FieldSpec& f) { return f.key == "frame_A"; }))
      continue;
    const auto& cases = type.conformance->cases;
    if (std::any_of(cases.begin(), cases.end(), [](const ConformanceCase& c) {
          return c.label.find("particle") != std::string::npos;
        }))
      continue;
    ++refusing;
    // A required field beyond the frames' (a screw's pitch) gets a value.
    std::string extra;
    for (const FieldSpec& f : fields)
      if (f.fallback.empty() && f.key != "name" && f.key != "bodies")
        extra += ", " + f.key + ": 0.01";
    const std::string text =
        "bodies:\n"
        "  - {name: rod, type: rigid_body, mass: 1, inertia: {ixx: 1, iyy: 1, izz: 1}, position: "
        "[0, 0, 0]}\n"
        "  - {name: ball, type: particle, mass: 1, position: [0, 0, 0]}\n"
        "joints:\n  - {name: joint, type: " +
        type.name + ", bodies: [rod, ball]" + extra + "}\n";
    try {
      load_yaml_model_from_string(text, "axes.yaml", registry);
      ADD_FAILURE() << type.name << " accepted a particle";
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("joint 'joint' (" + type.name + ")"), std::string::npos) << what;
      EXPECT_NE(what.find("body 'ball'"), std::string::npos) << what;
      EXPECT_NE(what.find("no axes"), std::string::npos) << what;
    }
  }
  EXPECT_GE(refusing, 7);  // revolute, prismatic, ... (not spherical)
  // A particle frame can only sit at the particle.
  try {
    SphericalJoint("s", nullptr, {}, &p, {Vector3(0.1, 0, 0), Matrix3::Identity()});
    ADD_FAILURE() << "a frame away from a particle was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("[0, 0, 0]"), std::string::npos) << e.what();
  }
}

TEST(Joints, BadJointInputIsRefused) {
  RigidBody r("rod", 1.0, Vector3::Zero(), Matrix3::Identity());
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message([&] { RevoluteJoint("j", &r, {}, &r, {}); }).find("to itself"),
            std::string::npos);
  EXPECT_NE(message([&] { RevoluteJoint("j", nullptr, {}, nullptr, {}); }).find("world"),
            std::string::npos);
  Matrix3 sheared = Matrix3::Identity();
  sheared(0, 1) = 0.1;
  EXPECT_NE(message([&] {
              FixedJoint("j", nullptr, {}, &r, {Vector3::Zero(), sheared});
            }).find("rotation matrix"),
            std::string::npos);
  EXPECT_NE(message([&] {
              DistanceJoint("j", nullptr, Vector3::Zero(), &r, Vector3::Zero(), 0.0);
            }).find("length must be positive"),
            std::string::npos);
}

// A planar four-bar of four spatial revolutes has 3 dependent rows (rank 35
// of 38, docs/theory.md, closed loops); with the loop closed by an in-plane revolute its 35
// rows are independent. (Scene builders below.)
struct Scene;
Scene make_fourbar(const Matrix3& Q, bool spatial_closure);

// ============================================================ rigid body

TEST(RigidBody, MassMatrixIsTheKineticEnergyOfTheMotion) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const auto body = random_body("b", rng);
    const X x{random3(rng), random_rotation(rng)};
    const Vector3 v_o = random3(rng), w = random3(rng, 3.0);
    const Vector v = body->rates(pose(x), v_o, w);
    // T = 1/2 m |v_cm|^2 + 1/2 w_B . J w_B, w_B the angular velocity in body axes.
    const Vector3 v_cm = v_o + w.cross(x.R * body->centre_of_mass());
    const Vector3 w_B = x.R.transpose() * w;
    const double T_ref =
        0.5 * body->mass() * v_cm.squaredNorm() + 0.5 * w_B.dot(body->inertia() * w_B);
    EXPECT_NEAR(0.5 * v.dot(body->mass_matrix() * v), T_ref, 1e-13 * T_ref);
    EXPECT_EQ(body->mass_matrix(), body->mass_matrix().transpose());
  }
}

TEST(RigidBody, PointAndDirectionMapsAndReadBack) {
  std::mt19937 rng(22);
  const auto body = random_body("b", rng);
  const X x{random3(rng), random_rotation(rng)};
  const Vector q = body->coordinates(pose(x));
  const Vector3 xi = random3(rng), n = random3(rng);
  EXPECT_LT((body->point_map(xi) * q - (x.p + x.R * xi)).norm(), 1e-14);
  EXPECT_LT((body->direction_map(n) * q - x.R * n).norm(), 1e-14);
  // point_map(c) picks phi.
  Matrix C = Matrix::Zero(3, 12);
  C.leftCols(3).setIdentity();
  EXPECT_EQ(body->point_map(body->centre_of_mass()), C);
  EXPECT_LT((RigidBody::orientation(q) - x.R).norm(), 1e-15);
  EXPECT_LT((body->origin_position(q) - x.p).norm(), 1e-14);
  const Vector3 v_o = random3(rng), w = random3(rng, 3.0);
  const Vector v = body->rates(pose(x), v_o, w);
  EXPECT_LT((RigidBody::angular_velocity(q, v) - w).norm(), 1e-14);
  EXPECT_LT((body->origin_velocity(v) - v_o).norm(), 1e-14);
  // Director rows hold at a pose; the rates are tangent (G v = 0).
  const auto directors = body->internal_constraints();
  ASSERT_EQ(directors.size(), 1u);
  EXPECT_EQ(directors[0]->name(), "b.directors");
  Vector g(6);
  Matrix G(6, 12);
  directors[0]->evaluate(q, 0.0, g);
  directors[0]->jacobian(q, 0.0, G);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((G * v).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(RigidBody, AngularMomentumFromDirectors) {
  // L = m phi x dphi + sum_ij E_ij d_i x dd_j equals m phi x dphi + R J R^T w
  // on the tangent space: sum_ij E_ij d_i x (w x d_j) = R (tr(E) I - E) R^T w
  // and tr(E) I - E = J.
  std::mt19937 rng(23);
  for (int trial = 0; trial < 5; ++trial) {
    const auto body = random_body("b", rng);
    const X x{random3(rng), random_rotation(rng)};
    const Vector3 w = random3(rng, 3.0);
    const Vector q = body->coordinates(pose(x));
    const Vector v = body->rates(pose(x), random3(rng), w);
    const Vector3 phi = q.head<3>(), phi_dot = v.head<3>();
    const Vector3 L_ref =
        body->mass() * phi.cross(phi_dot) + x.R * body->inertia() * x.R.transpose() * w;
    EXPECT_LT((body->angular_momentum(q, v) - L_ref).norm(), 1e-13 * L_ref.norm());
  }
}

TEST(RigidBody, InertiaAboutTheOriginIsShiftedToTheCentreOfMass) {
  const Vector3 c(0.3, -0.2, 0.5);
  const double m = 2.0;
  Matrix3 J;
  J << 0.5, 0.02, -0.01, 0.02, 0.4, 0.03, -0.01, 0.03, 0.3;
  const Matrix3 J_o = J + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  const RigidBody a("a", m, c, J, InertiaReference::CentreOfMass);
  const RigidBody b("b", m, c, J_o, InertiaReference::BodyOrigin);
  EXPECT_LT((a.inertia() - b.inertia()).norm(), 1e-15);
  EXPECT_LT((a.mass_matrix() - b.mass_matrix()).norm(), 1e-15);
  EXPECT_LT((a.euler_tensor() - (0.5 * J.trace() * Matrix3::Identity() - J)).norm(), 1e-16);
}

TEST(RigidBody, BadInertiaIsRefusedWithTheBodysName) {
  const double nan = std::nan("");
  const Vector3 c0 = Vector3::Zero();
  auto diag = [](double a, double b, double d) {
    return Vector3(a, b, d).asDiagonal().toDenseMatrix();
  };
  Matrix3 asym = diag(1, 1, 1);
  asym(0, 1) = 1e-3;
  Matrix3 with_nan = diag(1, 1, 1);
  with_nan(2, 2) = nan;
  struct Bad {
    double mass;
    Vector3 c;
    Matrix3 J;
    InertiaReference about;
    const char* expect;
  };
  const InertiaReference cm = InertiaReference::CentreOfMass;
  const std::vector<Bad> cases = {
      {0.0, c0, diag(1, 1, 1), cm, "mass must be positive"},
      {-1.0, c0, diag(1, 1, 1), cm, "mass must be positive"},
      {nan, c0, diag(1, 1, 1), cm, "mass must be positive and finite"},
      {1.0, Vector3(nan, 0, 0), diag(1, 1, 1), cm, "centre of mass must be finite"},
      {1.0, c0, with_nan, cm, "must be finite"},
      {1.0, c0, asym, cm, "not symmetric"},
      {1.0, c0, diag(1, 1, -0.1), cm, "not positive semidefinite"},
      {1.0, c0, diag(1, 1, 3), cm, "triangle inequality"},
      {1.0, c0, diag(0, 1, 1), cm, "r = 0.001 m"},
      {1.0, c0, diag(1, 2, 3), cm, "lamina"},
      {1.0, c0, diag(0, 0, 0), cm, "use type particle"},
      // About the origin, too small for the offset of the centre of mass.
      {1.0, Vector3(1, 0, 0), diag(1e-3, 1e-3, 1e-3), InertiaReference::BodyOrigin,
       "about the body origin"},
  };
  for (const Bad& b : cases) {
    try {
      RigidBody body("bad", b.mass, b.c, b.J, b.about);
      ADD_FAILURE() << "accepted: " << b.expect;
    } catch (const ModelError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("body 'bad': ", 0), 0u) << what;
      EXPECT_NE(what.find(b.expect), std::string::npos) << what;
    }
  }
  // The slender rod of the scenes (docs/theory.md) is accepted (r = 0.001 m), and a triangle
  // equality within the relative tolerance is not mistaken for a violation.
  EXPECT_NO_THROW(RigidBody("rod", 1.0, c0, diag(0.5e-6, 1.0 / 12, 1.0 / 12)));
  EXPECT_NO_THROW(RigidBody("box", 1.0, c0, diag(1, 2, 2.9999999)));
}

TEST(RigidBody, DirectorRowsDerivatives) {
  std::mt19937 rng(24);
  const auto body = random_body("b", rng);
  const auto directors = body->internal_constraints();
  const Constraint& d = *directors[0];
  EXPECT_EQ(d.rows(), 6);
  EXPECT_TRUE(d.is_quadratic());
  EXPECT_EQ(d.row_label(1), "d1.d2");
  EXPECT_EQ(d.row_label(3), "d2.d2 - 1");
  const Vector q = random_vector(rng, 12), v = random_vector(rng, 12), mu = random_vector(rng, 6);
  auto g = [&](const Vector& x) {
    Vector out(6);
    d.evaluate(x, 0.0, out);
    return out;
  };
  Matrix G(6, 12), H(12, 12);
  d.jacobian(q, 0.0, G);
  EXPECT_LT(relative_error(G, numeric_jacobian(g, q, 6)), 1e-9);
  d.hessian_contract(q, 0.0, mu, H);
  auto Gmu = [&](const Vector& x) {
    Matrix Gx(6, 12);
    d.jacobian(x, 0.0, Gx);
    return Vector(Gx.transpose() * mu);
  };
  EXPECT_LT(relative_error(H, numeric_jacobian(Gmu, q, 12)), 1e-9);
  // Constant (has_constant_hessian): the same at another q and t.
  EXPECT_TRUE(d.has_constant_hessian());
  Matrix H_elsewhere(12, 12);
  d.hessian_contract(q + v, 2.5, mu, H_elsewhere);
  EXPECT_TRUE(H_elsewhere == H);
  Vector bias(6);
  d.acceleration_bias(q, v, 0.0, bias);
  for (Index r = 0; r < 6; ++r) {
    Vector e = Vector::Zero(6);
    e[r] = 1.0;
    d.hessian_contract(q, 0.0, e, H);
    EXPECT_NEAR(bias[r], v.dot(H * v), 1e-12);
  }
  const Vector q2 = q + random_vector(rng, 12, 0.3);
  Matrix Gd(6, 12);
  d.discrete_gradient(q, q2, 0.0, Gd);
  EXPECT_LT((Gd * (q2 - q) - (g(q2) - g(q))).cwiseAbs().maxCoeff(), 1e-14);
}

// ================================================================ scenes

// A scene as docs/theory.md, scenes defines it, built in code (independent of the loader).
// Q rotates the whole world (positions, orientations, velocities, gravity).
struct Scene {
  System system;
  State initial;
  double energy_scale = 0.0;
  std::vector<const RigidBody*> bodies;
};

// A uniform slender rod: centre of mass at the midpoint of body x, inertia
// m r^2/2 axial and m L^2/12 transverse.
RigidBody& add_rod(System& s, const std::string& name, double m, double L) {
  return s.emplace_body<RigidBody>(
      name, m, Vector3(0.5 * L, 0, 0),
      Vector3(0.5 * m * kRodRadius * kRodRadius, m * L * L / 12, m * L * L / 12)
          .asDiagonal()
          .toDenseMatrix());
}

// Hinge frames: z along -y, so the joint angle is the scenes' relative angle (docs/theory.md).
FramePlacement hinge_at(const Vector3& p) { return {p, frame_around_axis(Vector3(0, -1, 0))}; }
FramePlacement world_hinge(const Matrix3& Q, const Vector3& p) {
  return {Q * p, Q * frame_around_axis(Vector3(0, -1, 0))};
}
// A rod at absolute angle phi (from +x towards +z): a rotation by phi about -y.
Matrix3 rod_rotation(const Matrix3& Q, double phi) { return Q * Ry(-phi); }

// Appends the coordinates and rates of `b` at pose (p, R) moving with (v, w).
void append_state(Scene& s, const RigidBody& b, const Vector3& p, const Matrix3& R,
                  const Vector3& v, const Vector3& w) {
  const Pose X{p, R};
  const Vector q = b.coordinates(X), v12 = b.rates(X, v, w);
  const Index n = s.initial.q.size();
  s.initial.q.conservativeResize(n + 12);
  s.initial.v.conservativeResize(n + 12);
  s.initial.q.tail(12) = q;
  s.initial.v.tail(12) = v12;
}

// Finalizes and checks that the given state is consistent (refusing to move it).
void finish(Scene& s, const Vector3& g) {
  std::vector<const Body*> all(s.bodies.begin(), s.bodies.end());
  if (g.norm() > 0) s.system.add_potential(std::make_unique<Gravity>("gravity", all, g));
  s.system.finalize();
  InitialState init;
  init.state = s.initial;
  make_consistent(s.system, init, InconsistentPolicy::Refuse);
  s.initial = init.state;
}

// S1 (n = 1), S2 (n = 2), S3 (m = L = 0.1): a straight horizontal chain at rest.
Scene make_chain(int n, double m, double L, const Matrix3& Q = Matrix3::Identity()) {
  Scene s;
  const RigidBody* previous = nullptr;
  for (int k = 1; k <= n; ++k) {
    RigidBody& rod = add_rod(s.system, "rod" + std::to_string(k), m, L);
    append_state(s, rod, Q * Vector3((k - 1) * L, 0, 0), rod_rotation(Q, 0.0), Vector3::Zero(),
                 Vector3::Zero());
    s.system.add_constraint(std::make_unique<RevoluteJoint>(
        "hinge" + std::to_string(k), previous,
        previous ? hinge_at(Vector3(L, 0, 0)) : world_hinge(Q, Vector3::Zero()), &rod,
        hinge_at(Vector3::Zero())));
    s.bodies.push_back(&rod);
    previous = &rod;
  }
  s.energy_scale = n * m * kG * L;
  finish(s, Q * Vector3(0, 0, -kG));
  return s;
}

// S4 with the scene's definition (docs/theory.md, scenes) as the initial state.
Scene make_fourbar(const Matrix3& Q, bool spatial_closure) {
  const double phi2 = 1.0471975511965976, phi3 = 0.5706129170220393, phi4 = 1.581333937590354;
  const double w2 = 2.0, w3 = -0.36054449844301845, w4 = 0.4061073795569093;
  const double a = 0.3, b = 1.0, c = 0.8;
  Scene s;
  RigidBody& crank = add_rod(s.system, "crank", a, a);
  RigidBody& coupler = add_rod(s.system, "coupler", b, b);
  RigidBody& rocker = add_rod(s.system, "rocker", c, c);
  const Vector3 A(0, 0, 0), B(a * std::cos(phi2), 0, a * std::sin(phi2)), D(1, 0, 0);
  const Vector3 vB(-a * w2 * std::sin(phi2), 0, a * w2 * std::cos(phi2));
  const Vector3 y = Q * Vector3::UnitY();
  append_state(s, crank, Q * A, rod_rotation(Q, phi2), Vector3::Zero(), -w2 * y);
  append_state(s, coupler, Q * B, rod_rotation(Q, phi3), Q * vB, -w3 * y);
  append_state(s, rocker, Q * D, rod_rotation(Q, phi4), Vector3::Zero(), -w4 * y);
  s.system.add_constraint(std::make_unique<RevoluteJoint>("A", nullptr, world_hinge(Q, A), &crank,
                                                          hinge_at(Vector3::Zero())));
  s.system.add_constraint(std::make_unique<RevoluteJoint>("B", &crank, hinge_at(Vector3(a, 0, 0)),
                                                          &coupler, hinge_at(Vector3::Zero())));
  s.system.add_constraint(std::make_unique<RevoluteJoint>("D", nullptr, world_hinge(Q, D), &rocker,
                                                          hinge_at(Vector3::Zero())));
  if (spatial_closure)
    s.system.add_constraint(std::make_unique<RevoluteJoint>(
        "C", &coupler, hinge_at(Vector3(b, 0, 0)), &rocker, hinge_at(Vector3(c, 0, 0))));
  else
    s.system.add_constraint(std::make_unique<InPlaneRevolute>(
        "C", &coupler, hinge_at(Vector3(b, 0, 0)), &rocker, hinge_at(Vector3(c, 0, 0))));
  s.bodies = {&crank, &coupler, &rocker};
  s.energy_scale = kG * (a * a + b * b + c * c);  // 16.9713 J
  if (spatial_closure) {
    // Not run: only its rows are examined (make_consistent tolerates them).
    s.system.add_potential(std::make_unique<Gravity>(
        "gravity", std::vector<const Body*>{&crank, &coupler, &rocker}, Q * Vector3(0, 0, -kG)));
    s.system.finalize();
    return s;
  }
  finish(s, Q * Vector3(0, 0, -kG));
  return s;
}

// Heavy symmetric top on a spherical joint at the origin, in exact steady
// precession (see models/heavy_top.yaml for the numbers).
struct Top {
  double m = 1.0, l = 0.1, A_cm = 0.006, C = 0.01, theta = kPi / 6, spin = 50.0;
  double A() const { return A_cm + m * l * l; }  // about the tip
  // Slow root of A W^2 cos(theta) - C spin W + m g l = 0.
  double precession() const {
    const double k = A() * std::cos(theta);
    return (C * spin - std::sqrt(C * C * spin * spin - 4 * k * m * kG * l)) / (2 * k);
  }
};

Scene make_heavy_top(const Top& t) {
  Scene s;
  RigidBody& top = s.system.emplace_body<RigidBody>(
      "top", t.m, Vector3(0, 0, t.l), Vector3(t.A_cm, t.A_cm, t.C).asDiagonal().toDenseMatrix());
  const Matrix3 R = Ry(t.theta);
  const double W = t.precession();
  const Vector3 w = W * Vector3::UnitZ() + (t.spin - W * std::cos(t.theta)) * R.col(2);
  append_state(s, top, Vector3::Zero(), R, Vector3::Zero(), w);
  s.system.add_constraint(
      std::make_unique<SphericalJoint>("pivot", nullptr, FramePlacement{}, &top, FramePlacement{}));
  s.bodies = {&top};
  finish(s, Vector3(0, 0, -kG));
  s.energy_scale = std::abs(s.system.energy(s.initial.q, s.initial.v));
  return s;
}

// The free T-handle of models/t_handle.yaml, centre of mass at rest.
Scene make_t_handle() {
  Scene s;
  const Vector3 c(0, 0.06, 0);
  const Matrix3 J_o = Vector3(0.00042760416666666674, 4.260416666666668e-05, 0.0004689583333333334)
                          .asDiagonal()
                          .toDenseMatrix();
  RigidBody& h =
      s.system.emplace_body<RigidBody>("handle", 0.1, c, J_o, InertiaReference::BodyOrigin);
  const Vector3 w(20.0, 0.01, 0.01);
  append_state(s, h, Vector3::Zero(), Matrix3::Identity(), -w.cross(c), w);
  s.bodies = {&h};
  finish(s, Vector3::Zero());
  s.energy_scale = s.system.energy(s.initial.q, s.initial.v);
  return s;
}

// Per step: the largest joint-row and director-row violations, plus a hook.
class Monitor final : public Observer {
 public:
  explicit Monitor(std::function<void(const State&)> each = {}) : each_(std::move(each)) {}
  void on_step(const State& s, const Sample&, const MetricsAccumulator& m) override {
    const System& sys = *system_;
    const Vector& g = m.last_constraints();
    for (std::size_t c = 0; c < sys.constraints().size(); ++c) {
      const auto& con = *sys.constraints()[c];
      const double worst = g.segment(sys.row_offset(c), con.rows()).cwiseAbs().maxCoeff();
      double& target = con.type() == "directors" ? director_max : joint_max;
      target = std::max(target, worst);
    }
    if (each_) each_(s);
  }
  void on_start(const System& system, const State&) override { system_ = &system; }
  double joint_max = 0.0, director_max = 0.0;

 private:
  const System* system_ = nullptr;
  std::function<void(const State&)> each_;
};

struct RunResult {
  RunSummary summary;
  double joint_max = 0.0, director_max = 0.0;
  State final;
  double iterations_per_step() const {
    return double(summary.newton_iterations_total) / double(summary.steps);
  }
  double us_per_step() const { return 1e6 * summary.seconds_per_step(); }
};

RunResult run(const Scene& s, double dt, double T, std::function<void(const State&)> each = {}) {
  HamiltonScheme scheme(s.system, HamiltonOptions{});
  Monitor monitor(std::move(each));
  RunOptions o;
  o.dt = dt;
  o.duration = T;
  o.energy_scale = s.energy_scale;
  RunResult r;
  r.summary = simulate(s.system, scheme, s.initial, o, &monitor);
  r.joint_max = monitor.joint_max;
  r.director_max = monitor.director_max;
  r.final = scheme.state();
  return r;
}

void report(const char* scene, const RunResult& r) {
  std::cout << "[ measured ] " << scene << ": " << r.summary.steps << " steps, max |dE|/E_s "
            << r.summary.energy.max_abs << ", joint rows " << r.joint_max << ", director rows "
            << r.director_max << ", velocity constraint " << r.summary.velocity.max_abs
            << ", Newton " << r.iterations_per_step() << " solves/step (max "
            << r.summary.newton_iterations_max << "), " << r.us_per_step() << " us/step\n";
  ::testing::Test::RecordProperty(std::string(scene) + "_us_per_step",
                                  std::to_string(r.us_per_step()));
}

Vector3 phi_of(const State& s, int body) { return s.q.segment<3>(12 * body); }

// ================================================================ physics

// S1 for 10^4 steps at dt = 1e-3, and its period against the exact one:
// released horizontally, T = 4 sqrt(I / (m g d)) K(sin 45 deg) with
// I = m L^2 / 3 about the pivot, d = L / 2, K(1/sqrt 2) = 1.854074677301372.
TEST(Physics, S1PendulumEnergyConstraintsAndPeriod) {
  const Scene s = make_chain(1, 1.0, 1.0);
  std::vector<double> turns;  // times where the angular rate changes sign
  double last_rate = 0.0, last_t = 0.0;
  const RunResult r = run(s, 1e-3, 10.0, [&](const State& st) {
    const double rate = RigidBody::angular_velocity(st.q.head(12), st.v.head(12)).y();
    if (last_rate != 0.0 && rate * last_rate < 0.0) {
      // Linear interpolation of the zero crossing.
      turns.push_back(last_t + (st.t - last_t) * last_rate / (last_rate - rate));
    }
    last_rate = rate;
    last_t = st.t;
  });
  report("S1", r);
  ASSERT_TRUE(r.summary.completed) << r.summary.failure->reason;
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.joint_max, 1e-12);
  EXPECT_LT(r.director_max, 1e-13);
  ASSERT_GE(turns.size(), 4u);
  // Turning points alternate between phi = -pi and phi = 0: a period spans two.
  const double period = turns[3] - turns[1];
  const double exact = 4.0 * std::sqrt((1.0 / 3.0) / (kG * 0.5)) * 1.854074677301372;
  std::cout << "[ measured ] S1 period " << period << " s, exact " << exact << " s\n";
  EXPECT_NEAR(period, exact, 2e-5 * exact) << "period " << period << " exact " << exact;
}

TEST(Physics, S2DoublePendulumEnergyAndConstraints) {
  const Scene s = make_chain(2, 1.0, 1.0);
  const RunResult r = run(s, 1e-3, 10.0);
  report("S2", r);
  ASSERT_TRUE(r.summary.completed) << r.summary.failure->reason;
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.joint_max, 1e-12);
  EXPECT_LT(r.director_max, 1e-13);
  EXPECT_LE(r.summary.newton_iterations_max, 8);
}

// Positions converge at second order: 0.5 s against dt = 1.25e-4.
TEST(Physics, S2PositionsAreSecondOrder) {
  const Scene s = make_chain(2, 1.0, 1.0);
  auto markers = [](const State& st) {
    // The elbow and the tip (docs/theory.md, scenes m0, m1): x = phi + (L/2) d1 for each rod.
    Vector out(6);
    for (int b = 0; b < 2; ++b)
      out.segment<3>(3 * b) = phi_of(st, b) + 0.5 * st.q.segment<3>(12 * b + 3);
    return out;
  };
  const Vector ref = markers(run(s, 1.25e-4, 0.5).final);
  std::vector<double> err;
  for (double dt : {4e-3, 2e-3, 1e-3}) err.push_back((markers(run(s, dt, 0.5).final) - ref).norm());
  std::cout << "[ measured ] S2 marker error at 0.5 s, dt 4e-3/2e-3/1e-3: " << err[0] << " "
            << err[1] << " " << err[2] << "\n";
  EXPECT_NEAR(std::log2(err[0] / err[1]), 2.0, 0.15);
  EXPECT_NEAR(std::log2(err[1] / err[2]), 2.0, 0.15);
}

TEST(Physics, S4FourBarClosedLoop) {
  const Scene s = make_fourbar(Matrix3::Identity(), false);
  // Independent rows: 18 director + 3 x 5 + 2 = 35 = rank, one degree of freedom.
  Matrix G(s.system.constraint_count(), s.system.coordinate_count());
  s.system.constraint_jacobian(s.initial.q, 0.0, G);
  EXPECT_EQ(G.rows(), 35);
  EXPECT_EQ(rank_of(G), 35);
#ifdef NDEBUG
  const RunResult r = run(s, 1e-3, 10.0);  // 10^4 steps, 3.2 crank turns
#else
  const RunResult r = run(s, 1e-3, 5.0);  // unoptimised (Debug + ASan): half
#endif
  report("S4", r);
  ASSERT_TRUE(r.summary.completed) << r.summary.failure->reason;
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.joint_max, 1e-12);
  EXPECT_LT(r.director_max, 1e-13);
}

TEST(Physics, S4WithFourSpatialRevolutesHasThreeDependentRows) {
  const Scene s = make_fourbar(Matrix3::Identity(), true);
  Matrix G(s.system.constraint_count(), s.system.coordinate_count());
  s.system.constraint_jacobian(s.initial.q, 0.0, G);
  EXPECT_EQ(G.rows(), 38);
  EXPECT_EQ(rank_of(G), 35);  // docs/theory.md, closed loops
}

// The same four-bar in a rotated world (gravity, positions and axes all
// rotated): no lucky zeros, the same bounds, and the rotated trajectory.
TEST(Physics, S4InARotatedWorldFrame) {
  const Matrix3 Q = rotation_from_axis_angle(Vector3(1, 2, 3), 0.7);
  const Scene plain = make_fourbar(Matrix3::Identity(), false);
  const Scene rotated = make_fourbar(Q, false);
  const RunResult a = run(plain, 1e-3, 2.0), b = run(rotated, 1e-3, 2.0);
  report("S4 rotated", b);
  ASSERT_TRUE(b.summary.completed) << b.summary.failure->reason;
  EXPECT_LT(b.summary.energy.max_abs, 1e-11);
  EXPECT_LT(b.joint_max, 1e-12);
  EXPECT_LT(b.director_max, 1e-13);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((Q * phi_of(a.final, k) - phi_of(b.final, k)).norm(), 1e-9) << "body " << k;
}

// Free T-handle spun about its intermediate axis: angular momentum exactly
// conserved (the director rows are rotation invariant), and the flip.
TEST(Physics, THandleConservesAngularMomentumAndFlips) {
  const Scene s = make_t_handle();
  const RigidBody& h = *s.bodies[0];
  const Vector3 L0 = h.angular_momentum(s.initial.q, s.initial.v);
  const Vector3 L_hat = L0.normalized();
  double worst = 0.0, lowest = 1.0;
  int flips = 0;
  double last = L_hat.dot(s.initial.q.segment<3>(3));
  const RunResult r = run(s, 1e-3, 10.0, [&](const State& st) {
    worst = std::max(worst, (h.angular_momentum(st.q, st.v) - L0).norm() / L0.norm());
    const double along = L_hat.dot(st.q.segment<3>(3));  // the intermediate axis d1 along L
    lowest = std::min(lowest, along);
    if (along * last < 0.0) ++flips;
    last = along;
  });
  report("T-handle", r);
  std::cout << "[ measured ] T-handle: max |L - L0|/|L0| " << worst << ", axis sign changes "
            << flips << "\n";
  ASSERT_TRUE(r.summary.completed) << r.summary.failure->reason;
  EXPECT_GT(L_hat.dot(s.initial.q.segment<3>(3)), 0.99);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(lowest, -0.99);  // turned over
  EXPECT_GE(flips, 2);
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.director_max, 1e-13);
}

// Heavy top in steady precession: the vertical angular momentum about the
// tip is conserved, the axis precesses at the exact steady rate (to the
// scheme's O(h^2)), and its tilt stays.
TEST(Physics, HeavyTopPrecessionAndVerticalAngularMomentum) {
  const Top t;
  const Scene s = make_heavy_top(t);
  const RigidBody& top = *s.bodies[0];
  const double Lz0 = top.angular_momentum(s.initial.q, s.initial.v).z();
  const double L_norm = top.angular_momentum(s.initial.q, s.initial.v).norm();
  double worst_Lz = 0.0, worst_tilt = 0.0, azimuth = 0.0;
  double last_az = std::atan2(s.initial.q[10], s.initial.q[9]);
  const double T = 2.0;
  const RunResult r = run(s, 1e-3, T, [&](const State& st) {
    worst_Lz = std::max(worst_Lz, std::abs(top.angular_momentum(st.q, st.v).z() - Lz0) / L_norm);
    const Vector3 axis = st.q.segment<3>(9);  // d3
    worst_tilt = std::max(worst_tilt, std::abs(std::acos(axis.z() / axis.norm()) - t.theta));
    const double az = std::atan2(axis.y(), axis.x());
    double d = az - last_az;
    if (d > kPi) d -= 2 * kPi;
    if (d < -kPi) d += 2 * kPi;
    azimuth += d;
    last_az = az;
  });
  report("heavy top", r);
  const double rate = azimuth / T, exact = t.precession();
  std::cout << "[ measured ] heavy top: precession " << rate << " rad/s, exact steady " << exact
            << " (fast-top " << t.m * kG * t.l / (t.C * t.spin) << "), max tilt change "
            << worst_tilt << " rad, max |dLz|/|L| " << worst_Lz << "\n";
  ASSERT_TRUE(r.summary.completed) << r.summary.failure->reason;
  EXPECT_LT(worst_Lz, 1e-12);
  EXPECT_NEAR(rate, exact, 1e-3 * exact);
  EXPECT_LT(worst_tilt, 1e-3);
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.joint_max, 1e-12);
}

TEST(Physics, StepsDoNotAllocate) {
  if (!kCountingMalloc) GTEST_SKIP() << "sanitizer build intercepts malloc";
  for (const Scene* s :
       {new Scene(make_chain(2, 1.0, 1.0)), new Scene(make_fourbar(Matrix3::Identity(), false))}) {
    std::unique_ptr<const Scene> owned(s);
    HamiltonScheme scheme(s->system, HamiltonOptions{});
    scheme.initialize(s->initial);
    scheme.advance(1e-3);  // the four-bar (71 unknowns) takes the sparse path
    const long before = g_allocations.load();
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(scheme.advance(1e-3).ok());
    EXPECT_EQ(g_allocations.load() - before, 0);
  }
}

// ================================================= model files (optional)

#if defined(HAMILTON_MODELS_DIR)

// The built-in registry, which includes the rigid bodies and joints.
ComponentRegistry rigid_registry() { return ComponentRegistry::builtin(); }

std::string model_text(const std::string& file) {
  std::ifstream in(std::string(HAMILTON_MODELS_DIR) + "/" + file);
  EXPECT_TRUE(in.good()) << file;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Model load_text(const std::string& text, const std::string& name = "bad.yaml") {
  return load_yaml_model_from_string(text, name, rigid_registry());
}
Model load_file(const std::string& file) { return load_text(model_text(file), file); }

void expect_same_start(const Model& m, const Scene& s, const char* file) {
  SCOPED_TRACE(file);
  ASSERT_EQ(m.system.coordinate_count(), s.system.coordinate_count());
  ASSERT_EQ(m.system.constraint_count(), s.system.constraint_count());
  EXPECT_LT((m.initial.state.q - s.initial.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((m.initial.state.v - s.initial.v).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((m.system.mass_matrix() - s.system.mass_matrix()).cwiseAbs().maxCoeff(), 1e-16);
  EXPECT_FALSE(m.consistency.moved_given_values());
  EXPECT_NEAR(m.simulation.energy_scale, s.energy_scale, 1e-12 * s.energy_scale);
}

TEST(ModelFiles, SceneFilesStartWhereTheCodeBuiltScenesStart) {
  expect_same_start(load_file("S1_pendulum.yaml"), make_chain(1, 1.0, 1.0), "S1");
  expect_same_start(load_file("S2_double_pendulum.yaml"), make_chain(2, 1.0, 1.0), "S2");
  expect_same_start(load_file("S3_chain_N10.yaml"), make_chain(10, 0.1, 0.1), "S3 N10");
  expect_same_start(load_file("S4_fourbar.yaml"), make_fourbar(Matrix3::Identity(), false), "S4");
  const Scene top = make_heavy_top(Top{});
  const Model top_file = load_file("heavy_top.yaml");
  EXPECT_LT((top_file.initial.state.v - top.initial.v).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((top_file.initial.state.q - top.initial.q).cwiseAbs().maxCoeff(), 1e-15);
  const Scene t = make_t_handle();
  const Model t_file = load_file("t_handle.yaml");
  EXPECT_LT((t_file.initial.state.q - t.initial.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((t_file.initial.state.v - t.initial.v).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((t_file.system.mass_matrix() - t.system.mass_matrix()).cwiseAbs().maxCoeff(), 1e-18);
}

TEST(ModelFiles, EveryRigidModelLoadsConsistentAndConserves) {
  for (const char* file :
       {"S1_pendulum.yaml", "S2_double_pendulum.yaml", "S3_chain_N10.yaml", "S4_fourbar.yaml",
        "slider_crank.yaml", "heavy_top.yaml", "t_handle.yaml"}) {
    SCOPED_TRACE(file);
    const Model m = load_file(file);
    EXPECT_FALSE(m.consistency.moved_given_values())
        << m.consistency.position_moved << " " << m.consistency.velocity_moved;
    HamiltonScheme scheme(m.system, HamiltonOptions{});
    RunOptions o;
    o.dt = m.simulation.dt;
    o.duration = 300 * m.simulation.dt;
    o.energy_scale = m.simulation.energy_scale;
    const RunSummary r = simulate(m.system, scheme, m.initial.state, o);
    ASSERT_TRUE(r.completed) << r.failure->reason;
    EXPECT_LT(r.energy.max_abs, 1e-12);
    EXPECT_LT(r.position.max_abs, 1e-12);
    EXPECT_TRUE(scheme.redundancy().dependent_rows.empty());  // the loops are closed in-plane
  }
  const Model n50 = load_file("S3_chain_N50.yaml");
  EXPECT_EQ(n50.system.coordinate_count(), 600);
  EXPECT_EQ(n50.system.constraint_count(), 550);
}

// World-coordinate anchors and axes give the frames the bodies' poses imply.
TEST(ModelFiles, WorldAnchorsMatchBodyFrames) {
  std::string text = model_text("S4_fourbar.yaml");
  auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace(
      "    frame_A: {position: [0.3, 0.0, 0.0], axis: [0, -1, 0]}   # crank tip\n"
      "    frame_B: {position: [0.0, 0.0, 0.0], axis: [0, -1, 0]}\n",
      "    anchor: [0.15, 0.0, 0.25980762113533157]\n    axis: [0, -1, 0]\n");
  replace(
      "    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}   # coupler's distal end\n"
      "    frame_B: {position: [0.8, 0.0, 0.0], axis: [0, -1, 0]}   # rocker's distal end\n",
      "    anchor: [0.9915700673773524, 0.0, 0.7999555839144932]\n    axis: [0, -1, 0]\n");
  const Model anchored = load_text(text, "anchored.yaml");
  const Model framed = load_file("S4_fourbar.yaml");
  EXPECT_LT(anchored.consistency.position_moved, 1e-15);
  for (const Model* m : {&anchored, &framed}) EXPECT_EQ(m->system.constraint_count(), 35);
  auto final_q = [](const Model& m) {
    HamiltonScheme scheme(m.system, HamiltonOptions{});
    RunOptions o;
    o.dt = 1e-3;
    o.duration = 0.5;
    o.energy_scale = m.simulation.energy_scale;
    simulate(m.system, scheme, m.initial.state, o);
    return Vector(scheme.state().q);
  };
  EXPECT_LT((final_q(anchored) - final_q(framed)).cwiseAbs().maxCoeff(), 1e-12);
}

// A small valid model; each bad-input case replaces some of its lines.
const char* const kRigidBase = testing::kRodAndBall;

// kRigidBase with the given lines (1-based) replaced; an empty text deletes.
std::string with_lines(const std::vector<std::pair<int, std::string>>& edits) {
  std::istringstream in(kRigidBase);
  std::ostringstream out;
  std::string line;
  for (int i = 1; std::getline(in, line); ++i) {
    const auto e =
        std::find_if(edits.begin(), edits.end(), [i](const auto& x) { return x.first == i; });
    if (e == edits.end())
      out << line << '\n';
    else if (!e->second.empty())
      out << e->second << '\n';
  }
  return out.str();
}

std::string error_of(const std::string& text) {
  try {
    load_text(text);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(ModelFiles, TheBaseModelLoadsAndTheDefaultLengthIsTheInitialDistance) {
  const Model m = load_text(kRigidBase);
  EXPECT_EQ(m.system.coordinate_count(), 15);
  EXPECT_EQ(m.system.constraint_count(), 6 + 5 + 1);
  EXPECT_FALSE(m.consistency.moved_given_values());
  // Between the rod's tip and a world point 0.5 m beyond it.
  const Model d = load_text(with_lines({{21, "    bodies: [rod, world]"},
                                        {22, "    point_A: [1.0, 0, 0]\n    point_B: [1.5, 0, 0]"},
                                        {23, ""}}));
  const auto* tie = dynamic_cast<const DistanceJoint*>(d.system.find_constraint("tie"));
  ASSERT_NE(tie, nullptr);
  EXPECT_DOUBLE_EQ(tie->length(), 0.5);
  // A particle's initial position is not known to the joint builder.
  EXPECT_NE(error_of(with_lines({{23, ""}})).find("give 'length'"), std::string::npos);
}

TEST(ModelFiles, BadRigidInputIsReportedWithItsLocation) {
  struct Case {
    int line;
    const char* text;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {6, "    inertia: {ixx: 0, iyy: 0.0833, izz: 0.0833}",
       "bad.yaml:2:5: bodies[0]: body 'rod': inertia has a zero principal moment"},
      {6, "    inertia: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]", "not symmetric"},
      {6, "    inertia: {ixx: 1, iyy: 1, izz: 1, ixz: 0.1, ixy: 0, iy_z: 0}",
       "bodies[0].inertia.iy_z: unknown key; did you mean 'iyz'?"},
      {6, "    inertia: {ixx: 1, iyy: 1, izz: 3}", "triangle inequality"},
      {8, "    orientation: {rpy: [0, 0, 0], matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}",
       "give only one of 'rpy', 'axis_angle' and 'matrix'"},
      {8, "    orientation: {matrix: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}",
       "not a rotation matrix"},
      {8, "    orientation: {axis_angle: {axis: [0, 0, 0], angle: 1}}", "must not be zero"},
      {8, "    inertia_about: com", "'com' is not one of 'centre_of_mass', 'body_origin'"},
      {16, "    bodies: [wrld, rod]", "bad.yaml:16:14: joints[0].bodies[0]: unknown body 'wrld'"},
      {16, "    bodies: [world, world]", "both sides are 'world'"},
      {16, "    bodies: [rod]", "expected a list of two bodies"},
      {16, "    bodies: [world, ball]", "no axes"},
      {17, "    frame_A: {positon: [0, 0, 0]}",
       "joints[0].frame_A.positon: unknown key; did you mean 'position'?"},
      {17, "    frame_A: {orientation: {rpy: [0, 0, 0]}, axis: [0, 1, 0]}", "not both"},
      {17, "    anchor: [0, 0, 0]", "not both"},
      {22, "    point_B: [1.0, 0, 0]", "body 'ball' is a particle and has no extent"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(with_lines({{c.line, c.text}}));
    EXPECT_NE(what.find(c.expect), std::string::npos) << c.text << "\n  got: " << what;
    EXPECT_EQ(what.rfind("bad.yaml:", 0), 0u) << what;
  }
}

// `inertia_axes`: a tensor given in axes turned 0.5 rad about body z. A spin
// about the tensor's own x axis, (cos 0.5, sin 0.5, 0) in body (= world)
// axes, has T = ixx w^2 / 2; about its z axis, izz w^2 / 2.
TEST(ModelFiles, InertiaInRotatedAxes) {
  const double w = 3.0;
  for (const auto& [spin, J] : {std::pair{"[2.6327476856711183, 1.438276615812609, 0]", 0.1},
                                std::pair{"[0, 0, 3.0]", 0.25}}) {
    const Model m = load_text(std::string(R"(
bodies:
  - name: box
    type: rigid_body
    mass: 2.0
    inertia: {ixx: 0.1, iyy: 0.2, izz: 0.25}
    inertia_axes: {axis_angle: {axis: [0, 0, 1], angle: 0.5}}
    position: [0, 0, 0]
    angular_velocity: )") + spin +
                              "\n");
    EXPECT_NEAR(m.system.kinetic_energy(m.initial.state.v), 0.5 * J * w * w, 1e-14) << spin;
  }
}

// `free` entries of a rigid body's position and velocity are solved from the joints.
TEST(ModelFiles, FreeOriginEntriesAreSolved) {
  const Model given = load_text(kRigidBase);
  const Model m =
      load_text(with_lines({{7, "    position: [free, 0, free]\n    velocity: [free, 0, 0]"}}));
  EXPECT_LT((m.initial.state.q - given.initial.state.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(m.initial.state.v.cwiseAbs().maxCoeff(), 1e-15);
  // Coincident points leave no default length.
  EXPECT_NE(error_of(with_lines({{21, "    bodies: [rod, world]"},
                                 {22, "    point_A: [1.0, 0, 0]\n    point_B: [1.0, 0, 0]"},
                                 {23, ""}}))
                .find("the two points coincide initially"),
            std::string::npos);
}

#endif  // HAMILTON_MODELS_DIR

}  // namespace
}  // namespace hamilton
