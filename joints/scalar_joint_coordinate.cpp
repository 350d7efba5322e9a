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

// y += sc H_c x + ss H_s x for an angle's invariants c and s (Bilinear:
// a . b), the axis map they share (x_M's, shared_a) applied once:
// La^T (sc Lbc x + ss Lbs x) + (sc Lbc^T + ss Lbs^T) La x.
template <class Bilinear, class In, class Out>
void add_invariant_hessians_times(const Bilinear& c, const Bilinear& s, bool shared_a, double sc,
                                  double ss, const In& x, Out&& y) {
  if (shared_a) {
    const Vector3 ax = c.a.rate(x);
    c.a.add_transpose_times(sc * c.b.rate(x) + ss * s.b.rate(x), y);
    c.b.add_transpose_times(sc * ax, y);
    s.b.add_transpose_times(ss * ax, y);
  } else {
    c.add_hessian_times(sc, x, y);
    s.add_hessian_times(ss, x, y);
  }
}

}  // namespace

ScalarJointCoordinate::Bilinear ScalarJointCoordinate::bilinear(const AffineMap& a,
                                                                const AffineMap& b) {
  return Bilinear{a, b};
}

ScalarJointCoordinate::LocalVector ScalarJointCoordinate::Bilinear::gradient(
    const VectorView& q) const {
  LocalVector g;
  value_and_gradient(q, g);
  return g;
}

double ScalarJointCoordinate::Bilinear::value_and_gradient(const VectorView& q,
                                                           LocalVector& g) const {
  const Vector3 av = a.value(q), bv = b.value(q);
  transpose_times(bv, av, g);
  return av.dot(bv);
}

ScalarJointCoordinate::LocalVector ScalarJointCoordinate::Bilinear::hessian_times(
    const VectorView& v) const {
  LocalVector out;
  transpose_times(b.rate(v), a.rate(v), out);
  return out;
}

void ScalarJointCoordinate::Bilinear::add_hessian_times(double scale, const VectorView& x,
                                                        VectorOut y) const {
  const Vector3 ax = a.rate(x), bx = b.rate(x);
  a.add_transpose_times(scale * bx, y);
  b.add_transpose_times(scale * ax, y);
}

void ScalarJointCoordinate::Bilinear::transpose_times(const Vector3& x, const Vector3& y,
                                                      LocalVector& out) const {
  // By the maps' scaled-identity blocks (affine_map.hpp) where they have them.
  out.setZero(a.L.cols());
  a.add_transpose_times(x, out);
  b.add_transpose_times(y, out);
}

ScalarJointCoordinate::ScalarJointCoordinate(const Frame& F, const Frame& M,
                                             JointCoordinateForm form)
    : kind_(form.kind), size_(F.origin().local_size()) {
  if (kind_ == JointCoordinateKind::Angle) {
    c_ = bilinear(M.axis(form.cos_M), F.axis(form.cos_F));
    s_ = bilinear(M.axis(form.sin_M), F.axis(form.sin_F));
    shared_a_ = form.cos_M == form.sin_M;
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

ScalarJointCoordinate::Expansion ScalarJointCoordinate::expand(const VectorView& q) const {
  Expansion x;
  x.of_ = this;
  const double c = c_.value_and_gradient(q, x.gc_);
  if (!is_angle()) {
    x.g_ = x.gc_;
    return x;
  }
  const double s = s_.value_and_gradient(q, x.gs_);
  const Vector2 p(c, s);
  const Vector2 g = atan2_gradient(p);
  const Matrix2 h = atan2_hessian(p);
  x.f_c_ = g[0];
  x.f_s_ = g[1];
  x.h_cc_ = h(0, 0);
  x.h_ss_ = h(1, 1);
  x.h_cs_ = h(0, 1);
  x.g_ = g[0] * x.gc_ + g[1] * x.gs_;
  return x;
}

ScalarJointCoordinate::LocalVector ScalarJointCoordinate::Expansion::hessian_times(
    const VectorView& v) const {
  // theta = f(c(q), s(q)): H v = J_pi^T (d2f) (J_pi v) + f_c H_c v + f_s H_s v.
  const Bilinear& c = of_->c_;
  if (!of_->is_angle()) return f_c_ * c.hessian_times(v);
  const double cv = gc_.dot(v), sv = gs_.dot(v);
  LocalVector out = (h_cc_ * cv + h_cs_ * sv) * gc_ + (h_cs_ * cv + h_ss_ * sv) * gs_;
  const Bilinear& s = of_->s_;
  add_invariant_hessians_times(c, s, of_->shared_a_, f_c_, f_s_, v, out);
  return out;
}

void ScalarJointCoordinate::Expansion::add_hessian(double scale, MatrixOut H) const {
  if (!of_->is_angle()) {
    of_->c_.a.add_product_hessian(of_->c_.b, scale, H);
    return;
  }
  // J_pi^T (d2f) J_pi + f_c H_c + f_s H_s: column j of the first term is
  // gc (d2f J_pi)_c,j + gs (d2f J_pi)_s,j; H_c and H_s by the frames' maps'
  // blocks (affine_map.hpp), mostly zero.
  for (Index j = 0; j < H.cols(); ++j) {
    const double uc = scale * (h_cc_ * gc_[j] + h_cs_ * gs_[j]);
    const double us = scale * (h_cs_ * gc_[j] + h_ss_ * gs_[j]);
    H.col(j) += uc * gc_ + us * gs_;
  }
  of_->c_.a.add_product_hessian(of_->c_.b, scale * f_c_, H);
  of_->s_.a.add_product_hessian(of_->s_.b, scale * f_s_, H);
}

void ScalarJointCoordinate::Expansion::add_outer_and_hessian_times(const LocalVector& w_c,
                                                                   const LocalVector& w_s,
                                                                   double scale,
                                                                   const MatrixView& X,
                                                                   MatrixOut Y) const {
  const Bilinear& c = of_->c_;
  if (!of_->is_angle()) {
    for (Index j = 0; j < X.cols(); ++j) {
      Y.col(j) += w_c.dot(X.col(j)) * gc_;
      c.add_hessian_times(scale, X.col(j), Y.col(j));
    }
    return;
  }
  // As add_hessian(): J_pi^T (d2f) (J_pi X) joins the rank-two term, then
  // f_c H_c X + f_s H_s X by the invariants' maps.
  const LocalVector u_c = w_c + scale * (h_cc_ * gc_ + h_cs_ * gs_);
  const LocalVector u_s = w_s + scale * (h_cs_ * gc_ + h_ss_ * gs_);
  const Bilinear& s = of_->s_;
  const double sc = scale * f_c_, ss = scale * f_s_;
  for (Index j = 0; j < X.cols(); ++j) {
    const auto x = X.col(j);
    auto y = Y.col(j);
    y += u_c.dot(x) * gc_ + u_s.dot(x) * gs_;
    add_invariant_hessians_times(c, s, of_->shared_a_, sc, ss, x, y);
  }
}

void ScalarJointCoordinate::gradient(const VectorView& q, VectorOut out) const {
  out = expand(q).gradient();
}

double ScalarJointCoordinate::rate(const VectorView& q, const VectorView& v) const {
  return expand(q).gradient().dot(v);
}

void ScalarJointCoordinate::add_hessian(const VectorView& q, double scale, MatrixOut H) const {
  expand(q).add_hessian(scale, H);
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
    c_.a.add_product_hessian(c_.b, 0.5 * scale, H);
    return;
  }
  const DiscreteAngle d = discrete_angle(q1, q2);
  H.noalias() += (scale * d.dg(0, 0)) * d.gc_m * d.gc_2.transpose();
  H.noalias() += (scale * d.dg(0, 1)) * d.gc_m * d.gs_2.transpose();
  H.noalias() += (scale * d.dg(1, 0)) * d.gs_m * d.gc_2.transpose();
  H.noalias() += (scale * d.dg(1, 1)) * d.gs_m * d.gs_2.transpose();
  c_.a.add_product_hessian(c_.b, 0.5 * scale * d.g[0], H);
  s_.a.add_product_hessian(s_.b, 0.5 * scale * d.g[1], H);
}

void ScalarJointCoordinate::add_discrete_gradient_derivative_times(const VectorView& q1,
                                                                   const VectorView& q2,
                                                                   double scale,
                                                                   const MatrixView& X,
                                                                   MatrixOut Y) const {
  if (!is_angle()) {
    for (Index j = 0; j < X.cols(); ++j) c_.add_hessian_times(0.5 * scale, X.col(j), Y.col(j));
    return;
  }
  // add_discrete_gradient_derivative()'s terms times each column.
  const DiscreteAngle d = discrete_angle(q1, q2);
  for (Index j = 0; j < X.cols(); ++j) {
    const auto x = X.col(j);
    auto y = Y.col(j);
    const double cx = d.gc_2.dot(x), sx = d.gs_2.dot(x);
    y += (scale * (d.dg(0, 0) * cx + d.dg(0, 1) * sx)) * d.gc_m +
         (scale * (d.dg(1, 0) * cx + d.dg(1, 1) * sx)) * d.gs_m;
    c_.add_hessian_times(0.5 * scale * d.g[0], x, y);
    s_.add_hessian_times(0.5 * scale * d.g[1], x, y);
  }
}

ScalarJointCoordinate::DiscreteAngle ScalarJointCoordinate::discrete_angle(
    const VectorView& q1, const VectorView& q2) const {
  // Gd = J_pi(qm)^T g_pi(pi1, pi2):
  // dGd/dq2 = J_pi(qm)^T (dg_pi/dpi2) J_pi(q2) + (g_c H_c + g_s H_s) / 2.
  const LocalVector qm = 0.5 * (q1 + q2);
  const Vector2 p1(c_.value(q1), s_.value(q1)), p2(c_.value(q2), s_.value(q2));
  const Vector2 pm = 0.5 * (p1 + p2);
  const double dtheta = increment(q1, q2);
  const Vector2 grad_m = atan2_gradient(pm);
  DiscreteAngle d;
  gonzalez_discrete_gradient(p1, p2, 1.0, 0.0, dtheta, grad_m, d.g);
  gonzalez_discrete_gradient_derivative(p1, p2, 1.0, 0.0, dtheta, grad_m, atan2_gradient(p2),
                                        atan2_hessian(pm), d.dg);
  d.gc_m = c_.gradient(qm);
  d.gs_m = s_.gradient(qm);
  d.gc_2 = c_.gradient(q2);
  d.gs_2 = s_.gradient(q2);
  return d;
}

}  // namespace hamilton
