#include "hamilton/reaction_forces.hpp"

#include <Eigen/Dense>

#include "hamilton/errors.hpp"
#include "joints/frame_joint.hpp"

namespace hamilton {

namespace {

// Where and in which axes the wrench of constraint `con` is reported, at
// local coordinates q (see the header).
struct Reporting {
  std::size_t body_index;  // in con.bodies()
  Vector3 point;
  Matrix3 axes;
};

Matrix3 axes_of(const Frame& f, const VectorView& q) {
  Matrix3 R;
  for (int k = 0; k < 3; ++k) R.col(k) = f.axis(k).value(q);
  return R;
}

Vector3 centre_of_mass(const Body& b, const VectorView& q_body) {
  return b.point_map(b.centre_of_mass()) * q_body;
}

Reporting reporting_of(const Constraint& con, const VectorView& q, Index body_offset_last) {
  const std::size_t last = con.bodies().size() - 1;
  if (const auto* fj = dynamic_cast<const FrameJoint*>(&con)) {
    const bool on_B = !fj->frame_B().on_world();
    const Frame& at = on_B ? fj->frame_B() : fj->frame_A();
    Matrix3 axes = Matrix3::Identity();
    if (fj->frame_A().has_axes())
      axes = axes_of(fj->frame_A(), q);
    else if (fj->frame_B().has_axes())
      axes = axes_of(fj->frame_B(), q);
    return {last, at.origin().value(q), axes};
  }
  const Body& b = *con.bodies()[last];
  return {last, centre_of_mass(b, q.segment(body_offset_last, b.coordinate_count())),
          Matrix3::Identity()};
}

// Body points at which a generalized force on the body's coordinates is
// represented by point forces: the centre of mass, and one metre along each
// body axis from it for a body with extent.
std::vector<Vector3> sample_points(const Body& b) {
  const Vector3 c = b.centre_of_mass();
  if (!b.has_extent()) return {c};
  return {c, c + Vector3::UnitX(), c + Vector3::UnitY(), c + Vector3::UnitZ()};
}

}  // namespace

JointReaction joint_reaction(const System& system, std::size_t c, const VectorView& q1,
                             const VectorView& q2, double t2, double h, const VectorView& lambda) {
  const Constraint& con = *system.constraints().at(c);
  if (con.bodies().empty())
    throw ModelError("joint '" + con.name() + "' acts on no body: it has no reaction");
  const int k = con.local_size();
  const int rows = con.rows();
  Vector l1(k), l2(k);
  gather(con, q1, l1);
  gather(con, q2, l2);
  const Vector lm = lambda.segment(system.row_offset(c), rows);
  Matrix Gd(rows, k);
  const bool step = h != 0.0 && l1 != l2;
  if (step)
    con.discrete_gradient(l1, l2, t2 - 0.5 * h, Gd);
  else
    con.jacobian(l2, t2, Gd);
  const Vector Q = -Gd.transpose() * lm;  // on the joint's local coordinates
  const Vector qm = step ? Vector(0.5 * (l1 + l2)) : l2;

  Index last_offset = 0;
  for (std::size_t b = 0; b + 1 < con.bodies().size(); ++b)
    last_offset += con.bodies()[b]->coordinate_count();
  // The point at the step midpoint, where the force acted; the axes at the
  // step end, where the directors are orthonormal to round-off.
  Reporting where = reporting_of(con, qm, last_offset);
  where.axes = reporting_of(con, l2, last_offset).axes;
  const Body& body = *con.bodies()[where.body_index];
  const Index n_b = body.coordinate_count();
  const auto q_b = qm.segment(last_offset, n_b);
  const auto Q_b = Q.segment(last_offset, n_b);

  // Q_b = A^T f with A the stacked point maps of the sample points.
  const std::vector<Vector3> xi = sample_points(body);
  Matrix A(3 * static_cast<Index>(xi.size()), n_b);
  for (std::size_t i = 0; i < xi.size(); ++i)
    A.middleRows(3 * static_cast<Index>(i), 3) = body.point_map(xi[i]);
  const Vector f = A.transpose().completeOrthogonalDecomposition().solve(Vector(Q_b));
  const Vector x = A * q_b;

  JointReaction r;
  r.joint = con.name();
  r.body = body.name();
  r.point = where.point;
  r.axes = where.axes;
  r.force_world.setZero();
  r.torque_world.setZero();
  for (std::size_t i = 0; i < xi.size(); ++i) {
    const Vector3 fi = f.segment<3>(3 * static_cast<Index>(i));
    const Vector3 xi_w = x.segment<3>(3 * static_cast<Index>(i));
    r.force_world += fi;
    r.torque_world += (xi_w - where.point).cross(fi);
  }
  r.force = where.axes.transpose() * r.force_world;
  r.torque = where.axes.transpose() * r.torque_world;
  return r;
}

bool multipliers_of_step(const Scheme& scheme) {
  return scheme.name() == "endpoint" || scheme.name() == "midpoint";
}

void require_multipliers(const Scheme& scheme) {
  if (scheme.name() == "implicit")
    throw ModelError(
        "reaction forces: scheme 'implicit' eliminates the constraint and has no "
        "multipliers; use endpoint, cvode or ida");
}

std::vector<JointReaction> joint_reactions(const System& system, const VectorView& q1,
                                           const VectorView& q2, double t2, double h,
                                           const VectorView& lambda) {
  std::vector<JointReaction> out;
  for (std::size_t c = system.internal_constraint_count(); c < system.constraints().size(); ++c)
    out.push_back(joint_reaction(system, c, q1, q2, t2, h, lambda));
  return out;
}

}  // namespace hamilton
