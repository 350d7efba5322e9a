#include "scalar_joint_coordinate.hpp"

#include <cmath>
#include <sstream>

#include "frame.hpp"
#include "frame_joint.hpp"
#include "hamilton/discrete_gradient.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

// The Frame pair of `joint` and the form of its coordinate `index`, or a
// ModelError that says which joints have one.
const FrameJoint& frame_joint_with(const Constraint& joint, int index, JointCoordinateForm& form) {
  const auto* fj = dynamic_cast<const FrameJoint*>(&joint);
  std::optional<JointCoordinateForm> f;
  if (fj && index >= 0 && index < fj->joint_coordinate_count()) f = fj->coordinate_form(index);
  if (!f) {
    std::ostringstream s;
    s << "joint '" << joint.name() << "' (" << joint.type() << ") has no ";
    if (fj && index >= 0 && index < fj->joint_coordinate_count())
      s << "angle or displacement coordinate '" << fj->joint_coordinate_name(index) << "'";
    else
      s << "joint coordinate " << index;
    s << " that an element can act on; revolute, in_plane_revolute, prismatic, cylindrical, "
         "planar, screw and universal joints have them";
    throw ModelError(s.str());
  }
  form = *f;
  return *fj;
}

// atan2(s, c) derivatives in the (c, s) plane.
Vector2 atan2_gradient(const Vector2& p) {  // (d/dc, d/ds)
  const double r2 = p.squaredNorm();
  return Vector2(-p[1] / r2, p[0] / r2);
}
Matrix2 atan2_hessian(const Vector2& p) {
  const double c = p[0], s = p[1], r4 = p.squaredNorm() * p.squaredNorm();
  Matrix2 H;
  H << 2 * s * c, s * s - c * c, s * s - c * c, -2 * s * c;
  return H / r4;
}

}  // namespace

ScalarJointCoordinate::Bilinear ScalarJointCoordinate::bilinear(const AffineMap& a,
                                                                const AffineMap& b) {
  Bilinear out{a, b, LocalMatrix()};
  out.H = a.L.transpose() * b.L;
  out.H += b.L.transpose() * a.L;
  return out;
}

ScalarJointCoordinate::LocalVector ScalarJointCoordinate::Bilinear::gradient(
    const VectorView& q) const {
  LocalVector g = a.L.transpose() * b.value(q);
  g.noalias() += b.L.transpose() * a.value(q);
  return g;
}

ScalarJointCoordinate::ScalarJointCoordinate(const Frame& F, const Frame& M,
                                             JointCoordinateForm form)
    : kind_(form.kind), size_(F.origin().local_size()) {
  if (kind_ == JointCoordinateKind::Angle) {
    c_ = bilinear(M.axis(form.cos_M), F.axis(form.cos_F));
    s_ = bilinear(M.axis(form.sin_M), F.axis(form.sin_F));
  } else {
    c_ = bilinear(M.origin() - F.origin(), F.axis(form.axis));
  }
}

ScalarJointCoordinate ScalarJointCoordinate::for_element(const std::string& owner,
                                                         const Constraint& joint, int index) {
  try {
    return ScalarJointCoordinate(joint, index);
  } catch (const ModelError& e) {
    throw ModelError(owner + ": " + e.what());
  }
}

ScalarJointCoordinate::ScalarJointCoordinate(const Constraint& joint, int index)
    : ScalarJointCoordinate([&]() -> ScalarJointCoordinate {
        JointCoordinateForm form{JointCoordinateKind::Displacement};
        const FrameJoint& fj = frame_joint_with(joint, index, form);
        return ScalarJointCoordinate(fj.frame_A(), fj.frame_B(), form);
      }()) {}

double ScalarJointCoordinate::value(const VectorView& q) const {
  if (!is_angle()) return c_.value(q);
  return std::atan2(s_.value(q), c_.value(q));
}

double ScalarJointCoordinate::increment(const VectorView& q1, const VectorView& q2) const {
  if (!is_angle()) return c_.value(q2) - c_.value(q1);
  const double c1 = c_.value(q1), s1 = s_.value(q1), c2 = c_.value(q2), s2 = s_.value(q2);
  return std::atan2(c1 * s2 - s1 * c2, c1 * c2 + s1 * s2);
}

void ScalarJointCoordinate::gradient(const VectorView& q, VectorOut out) const {
  if (!is_angle()) {
    out = c_.gradient(q);
    return;
  }
  const Vector2 g = atan2_gradient(Vector2(c_.value(q), s_.value(q)));
  out = g[0] * c_.gradient(q) + g[1] * s_.gradient(q);
}

double ScalarJointCoordinate::rate(const VectorView& q, const VectorView& v) const {
  LocalVector g(size_);
  gradient(q, g);
  return g.dot(v);
}

void ScalarJointCoordinate::add_hessian(const VectorView& q, double scale, MatrixOut H) const {
  if (!is_angle()) {
    H += scale * c_.H;
    return;
  }
  // theta = f(c(q), s(q)): J_pi^T (d2f) J_pi + f_c H_c + f_s H_s.
  const Vector2 p(c_.value(q), s_.value(q));
  const Vector2 g = atan2_gradient(p);
  const Matrix2 h = atan2_hessian(p);
  const LocalVector gc = c_.gradient(q), gs = s_.gradient(q);
  H.noalias() += (scale * h(0, 0)) * gc * gc.transpose();
  H.noalias() += (scale * h(1, 1)) * gs * gs.transpose();
  H.noalias() += (scale * h(0, 1)) * (gc * gs.transpose() + gs * gc.transpose());
  H += (scale * g[0]) * c_.H + (scale * g[1]) * s_.H;
}

void ScalarJointCoordinate::discrete_gradient(const VectorView& q1, const VectorView& q2,
                                              VectorOut out) const {
  const LocalVector qm = 0.5 * (q1 + q2);
  if (!is_angle()) {
    out = c_.gradient(qm);  // exact: d is bilinear
    return;
  }
  const Vector2 p1(c_.value(q1), s_.value(q1)), p2(c_.value(q2), s_.value(q2));
  const Vector2 pm = 0.5 * (p1 + p2);
  Vector2 g;
  gonzalez_discrete_gradient(p1, p2, 1.0, 0.0, increment(q1, q2), atan2_gradient(pm), g);
  out = g[0] * c_.gradient(qm) + g[1] * s_.gradient(qm);
}

void ScalarJointCoordinate::add_discrete_gradient_derivative(const VectorView& q1,
                                                             const VectorView& q2, double scale,
                                                             MatrixOut H) const {
  if (!is_angle()) {
    H += (0.5 * scale) * c_.H;
    return;
  }
  // Gd = J_pi(qm)^T g_pi(pi1, pi2):
  // dGd/dq2 = J_pi(qm)^T (dg_pi/dpi2) J_pi(q2) + (g_c H_c + g_s H_s) / 2.
  const LocalVector qm = 0.5 * (q1 + q2);
  const Vector2 p1(c_.value(q1), s_.value(q1)), p2(c_.value(q2), s_.value(q2));
  const Vector2 pm = 0.5 * (p1 + p2);
  const double dtheta = increment(q1, q2);
  const Vector2 grad_m = atan2_gradient(pm);
  Vector2 g;
  gonzalez_discrete_gradient(p1, p2, 1.0, 0.0, dtheta, grad_m, g);
  Matrix2 dg;
  gonzalez_discrete_gradient_derivative(p1, p2, 1.0, 0.0, dtheta, grad_m, atan2_gradient(p2),
                                        atan2_hessian(pm), dg);
  const LocalVector gc_m = c_.gradient(qm), gs_m = s_.gradient(qm);
  const LocalVector gc_2 = c_.gradient(q2), gs_2 = s_.gradient(q2);
  H.noalias() += (scale * dg(0, 0)) * gc_m * gc_2.transpose();
  H.noalias() += (scale * dg(0, 1)) * gc_m * gs_2.transpose();
  H.noalias() += (scale * dg(1, 0)) * gs_m * gc_2.transpose();
  H.noalias() += (scale * dg(1, 1)) * gs_m * gs_2.transpose();
  H += (0.5 * scale * g[0]) * c_.H + (0.5 * scale * g[1]) * s_.H;
}

}  // namespace hamilton
