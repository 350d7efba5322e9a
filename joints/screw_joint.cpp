#include "screw_joint.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "frame_yaml.hpp"
#include "hamilton/discrete_gradient.hpp"
#include "hamilton/errors.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

ScrewJoint::ScrewJoint(std::string name, const Body* body_A, const FramePlacement& X_AF,
                       const Body* body_B, const FramePlacement& X_BM, double pitch)
    : FrameJoint(std::move(name), "screw", body_A, X_AF, body_B, X_BM, true),
      FrameTreeJoint(frame_A(), frame_B()),
      pitch_(pitch) {
  if (!std::isfinite(pitch) || pitch == 0.0) {
    std::ostringstream s;
    s << "joint '" << this->name()
      << "' (screw): the pitch must be finite and non-zero (m/rad), got " << pitch;
    throw ModelError(s.str());
  }
  add_axis_rows();
  add_offset_row(0);
  add_offset_row(1);
  const Frame& F = frame_A();
  const Frame& M = frame_B();
  auto invariant = [](const AffineMap& a, const AffineMap& b, double scale) {
    Invariant out{a, b, scale, LocalMatrix()};
    out.H = scale * (a.L.transpose() * b.L + b.L.transpose() * a.L);
    return out;
  };
  pi_ = {invariant(M.axis(0), F.axis(0), 1.0), invariant(M.axis(0), F.axis(1), 1.0),
         invariant(M.origin() - F.origin(), F.axis(2), 1.0 / pitch)};
}

std::string ScrewJoint::row_label(int r) const {
  return r < BilinearConstraint::rows() ? BilinearConstraint::row_label(r) : "helix";
}

Vector3 ScrewJoint::invariants(const VectorView& q, Jacobian3* J) const {
  Vector3 pi;
  for (int k = 0; k < 3; ++k) {
    const Invariant& inv = pi_[static_cast<std::size_t>(k)];
    const Vector3 a = inv.a.value(q), b = inv.b.value(q);
    pi[k] = inv.scale * a.dot(b);
    if (J) J->row(k) = inv.scale * (b.transpose() * inv.a.L + a.transpose() * inv.b.L);
  }
  return pi;
}

double ScrewJoint::f(const Vector3& pi) const {
  return pitch_ * (pi[0] * std::sin(pi[2]) - pi[1] * std::cos(pi[2]));
}

Vector3 ScrewJoint::f_gradient(const Vector3& pi) const {
  const double sn = std::sin(pi[2]), cs = std::cos(pi[2]);
  return pitch_ * Vector3(sn, -cs, pi[0] * cs + pi[1] * sn);
}

Matrix3 ScrewJoint::f_hessian(const Vector3& pi) const {
  const double sn = std::sin(pi[2]), cs = std::cos(pi[2]);
  Matrix3 H;
  H << 0.0, 0.0, cs, 0.0, 0.0, sn, cs, sn, -pi[0] * sn + pi[1] * cs;
  return pitch_ * H;
}

void ScrewJoint::evaluate(const VectorView& q, double t, VectorOut g) const {
  const Index m0 = BilinearConstraint::rows();
  BilinearConstraint::evaluate(q, t, g.head(m0));
  g[m0] = f(invariants(q, nullptr));
}

void ScrewJoint::jacobian(const VectorView& q, double t, MatrixOut G) const {
  const Index m0 = BilinearConstraint::rows();
  BilinearConstraint::jacobian(q, t, G.topRows(m0));
  Jacobian3 J(3, q.size());
  const Vector3 pi = invariants(q, &J);
  G.row(m0) = f_gradient(pi).transpose() * J;
}

void ScrewJoint::hessian_contract(const VectorView& q, double t, const VectorView& mu,
                                  MatrixOut H) const {
  const Index m0 = BilinearConstraint::rows();
  BilinearConstraint::hessian_contract(q, t, mu.head(m0), H);
  Jacobian3 J(3, q.size());
  const Vector3 pi = invariants(q, &J);
  const Vector3 df = f_gradient(pi);
  const double w = mu[m0];
  for (int k = 0; k < 3; ++k) H += (w * df[k]) * pi_[static_cast<std::size_t>(k)].H;
  H.noalias() += J.transpose() * (w * f_hessian(pi)) * J;
}

void ScrewJoint::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                   MatrixOut Gd) const {
  const Index m0 = BilinearConstraint::rows();
  const ScalarJointCoordinate::LocalVector qm = 0.5 * (q1 + q2);
  BilinearConstraint::jacobian(qm, t, Gd.topRows(m0));  // bilinear rows: exact at the midpoint
  Jacobian3 Jm(3, q1.size());
  invariants(qm, &Jm);
  const Vector3 pi1 = invariants(q1, nullptr), pi2 = invariants(q2, nullptr);
  Vector3 dG;
  gonzalez_discrete_gradient(pi1, pi2, 1.0, f(pi1), f(pi2), f_gradient(0.5 * (pi1 + pi2)), dG);
  Gd.row(m0) = dG.transpose() * Jm;
}

void ScrewJoint::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2, double t,
                                              const VectorView& mu, MatrixOut H) const {
  const Index m0 = BilinearConstraint::rows();
  const ScalarJointCoordinate::LocalVector qm = 0.5 * (q1 + q2);
  // Bilinear rows: G(qm), whose q2-derivative is half the constant Hessian.
  BilinearConstraint::hessian_contract(qm, t, mu.head(m0), H);
  H *= 0.5;
  Jacobian3 Jm(3, q1.size()), J2(3, q1.size());
  invariants(qm, &Jm);
  const Vector3 pi1 = invariants(q1, nullptr), pi2 = invariants(q2, &J2);
  const Vector3 pim = 0.5 * (pi1 + pi2);
  const double f1 = f(pi1), f2 = f(pi2);
  const Vector3 grad_m = f_gradient(pim);
  Vector3 dG;
  gonzalez_discrete_gradient(pi1, pi2, 1.0, f1, f2, grad_m, dG);
  Matrix3 D;
  gonzalez_discrete_gradient_derivative(pi1, pi2, 1.0, f1, f2, grad_m, f_gradient(pi2),
                                        f_hessian(pim), D);
  // Gd = Jm^T dG(pi1, pi(q2)): Jm's rows move with qm (half of each H_k),
  // dG with pi2 (D J2).
  const double w = mu[m0];
  for (int k = 0; k < 3; ++k) H += (0.5 * w * dG[k]) * pi_[static_cast<std::size_t>(k)].H;
  H.noalias() += Jm.transpose() * (w * D) * J2;
}

void ScrewJoint::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                   VectorOut bias) const {
  const Index m0 = BilinearConstraint::rows();
  BilinearConstraint::acceleration_bias(q, v, t, bias.head(m0));
  Jacobian3 J(3, q.size());
  const Vector3 pi = invariants(q, &J);
  const Vector3 df = f_gradient(pi);
  const Vector3 pi_dot = J * v;
  double b = pi_dot.dot(f_hessian(pi) * pi_dot);
  for (int k = 0; k < 3; ++k) b += df[k] * v.dot(pi_[static_cast<std::size_t>(k)].H * v);
  bias[m0] = b;
}

void ScrewJoint::twist_normal_to(const VectorView& q, const Vector3& grad, MatrixOut S,
                                 MatrixOut U_w, MatrixOut U_nu) const {
  const Vector3 x = frame_A().axis(0).value(q), y = frame_A().axis(1).value(q),
                z = frame_A().axis(2).value(q), x_M = frame_B().axis(0).value(q);
  const Vector3 slide = x.cross(y);
  // A common rotation keeps (c, s, u); a relative turn w_B - w_A = z_F
  // moves c = x_M . x_F and s = x_M . y_F by z_F . (x_M x x_F) and
  // z_F . (x_M x y_F); a slide along x_F x y_F moves u by (x_F x y_F) . z_F / pitch.
  const double by_turn = grad[0] * z.dot(x_M.cross(x)) + grad[1] * z.dot(x_M.cross(y));
  const double by_slide = grad[2] * slide.dot(z) / pitch_;
  S.col(0) = z;
  U_w = common_rotation_of(frame_separation(q));
  U_nu.col(0) = (-by_turn / by_slide) * slide;
}

void ScrewJoint::relative_twist(const VectorView& q, MatrixOut S, MatrixOut U_w,
                                MatrixOut U_nu) const {
  twist_normal_to(q, f_gradient(invariants(q, nullptr)), S, U_w, U_nu);
}

void ScrewJoint::discrete_relative_twist(const VectorView& q1, const VectorView& q2, MatrixOut S,
                                         MatrixOut U_w, MatrixOut U_nu) const {
  const ScalarJointCoordinate::LocalVector qm = 0.5 * (q1 + q2);
  const Vector3 pi1 = invariants(q1, nullptr), pi2 = invariants(q2, nullptr);
  Vector3 dG;
  gonzalez_discrete_gradient(pi1, pi2, 1.0, f(pi1), f(pi2), f_gradient(0.5 * (pi1 + pi2)), dG);
  twist_normal_to(qm, dG, S, U_w, U_nu);
}

// The start: z_F (0-2), s (3-5), z_F normalized (6-8), the helix's offset e (9).
void ScrewJoint::motion_start(const VectorView& q, MotionStart& start) const {
  const Vector3 pi = invariants(q, nullptr);
  slide_start(q, start);
  start.segment<3>(6) = start.segment<3>(0).normalized();
  // The helix holds where u - theta is a multiple of pi: the offset from the nearest one.
  start[9] = std::remainder(pi[2] - std::atan2(pi[1], pi[0]), std::numbers::pi);
}

void ScrewJoint::relative_motion_from(const MotionStart& start, const Matrix3& dQ_A,
                                      const VectorView& nu, Matrix3& dR_rel, Vector3& ds) const {
  dR_rel = rotation_increment_about(start.segment<3>(6), nu[0]);
  ds = slide_from(start, dQ_A, pitch_ * (nu[0] - start[9]));
}

void ScrewJoint::joint_coordinates(const VectorView& q, const VectorView& v, VectorOut position,
                                   VectorOut rate) const {
  angle_about_z(state_A(q, v), state_B(q, v), position[0], rate[0]);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, screw) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a helical joint: turns about the frames' z axis and advances pitch * angle along it "
      "(5 rows); coordinate the angle";
  t.fields = frame_joint_fields();
  t.fields.push_back({"pitch", "m/rad", "", "advance per radian (lead / 2 pi); > 0: right-handed"});
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const JointFrames f = read_joint_frames(node, ctx);
    const double pitch = node.required("pitch").number();  // m/rad
    return std::make_unique<ScrewJoint>(name, f.A, f.X_AF, f.B, f.X_BM, pitch);
  };
  t.conformance = ConformanceFixture{{false, false, 1, false, true},
                                     frame_joint_cases("screw", true, ", pitch: 0.05")};
  // Half a turn round: the helix row through theta = pi.
  t.conformance->cases.push_back(
      {"near theta = pi",
       "bodies:\n"
       "  - {name: nut, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.1, izz: 0.15},\n"
       "     position: [0, 0, 0.157075], orientation: {rpy: [0, 0, 3.14150]},\n"
       "     angular_velocity: [0, 0, 2]}\n"
       "joints:\n"
       "  - {name: tested, type: screw, bodies: [world, nut], pitch: 0.05}\n",
       1e-4});
  return t;
}
