#include "point_on_surface.hpp"

#include "hamilton/body.hpp"
#include "hamilton/discrete_gradient.hpp"
#include "hamilton/errors.hpp"
#include "model/component_registry.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

PointOnSurface::PointOnSurface(std::string name, const Body& body, const Vector3& point_B,
                               std::shared_ptr<const Surface> surface)
    : Constraint(std::move(name), {&body}),
      B_(body.point_map(point_B)),
      surface_(std::move(surface)) {
  if (B_.cols() > 12)
    throw ModelError("joint '" + this->name() + "': body has too many coordinates");
  if (!surface_) throw ModelError("joint '" + this->name() + "': no surface given");
  capability_ = {&body, surface_->as_graph()};
  particle_ = B_.cols() == 3;
  if (particle_) B3_ = B_;
  identity_ = particle_ && B3_ == Matrix3::Identity();
}

std::string PointOnSurface::row_label(int) const { return "on " + surface_->describe(); }

void PointOnSurface::evaluate(const VectorView& q, double, VectorOut g) const {
  g[0] = surface_->value(point(q));
}

void PointOnSurface::jacobian(const VectorView& q, double, MatrixOut G) const {
  const Vector3 grad = surface_->gradient(point(q));
  if (identity_)
    G.row(0).head<3>() = grad.transpose();
  else if (particle_)
    G.row(0).head<3>().noalias() = grad.transpose() * B3_;
  else
    G.noalias() = grad.transpose() * B_;
}

void PointOnSurface::hessian_contract(const VectorView& q, double, const VectorView& mu,
                                      MatrixOut H) const {
  const Vector3 x = point(q);
  const PointMap HB = surface_->hessian(x) * B_;
  H.noalias() = mu[0] * (B_.transpose() * HB);
}

void PointOnSurface::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                       MatrixOut Gd) const {
  if (surface_->is_quadratic()) {
    if (particle_) {  // the default's midpoint Jacobian, on fixed-size vectors
      const Vector3 qm = 0.5 * (q1.head<3>() + q2.head<3>());
      if (identity_)
        Gd.row(0).head<3>() = surface_->gradient(qm).transpose();
      else
        Gd.row(0).head<3>().noalias() = surface_->gradient(B3_ * qm).transpose() * B3_;
      return;
    }
    Constraint::discrete_gradient(q1, q2, t, Gd);
    return;
  }
  const Vector3 x1 = point(q1), x2 = point(q2);
  const Vector3 xm = 0.5 * (x1 + x2);
  const Vector3 grad_m = surface_->gradient(xm);
  Vector3 dF;
  gonzalez_discrete_gradient(x1, x2, surface_->length_scale(), surface_->value(x1),
                             surface_->value(x2), grad_m, dF);
  Gd.noalias() = dF.transpose() * B_;
}

void PointOnSurface::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                  double t, const VectorView& mu,
                                                  MatrixOut H) const {
  if (surface_->is_quadratic()) {
    Constraint::discrete_gradient_derivative(q1, q2, t, mu, H);
    return;
  }
  // d/dq2 (Gd^T mu) = mu B^T (d dF/dx2) B.
  const Vector3 x1 = point(q1), x2 = point(q2);
  const Vector3 xm = 0.5 * (x1 + x2);
  const Vector3 grad_m = surface_->gradient(xm), grad_2 = surface_->gradient(x2);
  const Matrix3 hess_m = surface_->hessian(xm);
  Matrix3 J;
  gonzalez_discrete_gradient_derivative(x1, x2, surface_->length_scale(), surface_->value(x1),
                                        surface_->value(x2), grad_m, grad_2, hess_m, J);
  const PointMap JB = J * B_;
  H.noalias() = mu[0] * (B_.transpose() * JB);
}

void PointOnSurface::acceleration_bias(const VectorView& q, const VectorView& v, double,
                                       VectorOut bias) const {
  const Vector3 xdot = point(v);
  const Vector3 x = point(q);
  bias[0] = xdot.dot(surface_->hessian(x) * xdot);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, point_on_surface) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a body point held on a surface g(x) = 0 (1 row)";
  t.fields = {
      {"name", "", "", "the joint's name"},
      {"body", "", "", "the body"},
      {"point", "m", "[0, 0, 0]", "in the body's frame (a particle: its position)"},
      {"surface", "", "", "a surface map with its own type: (multibody-sim types lists them)"},
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);  // body frame, m
    auto surface = ctx.registry.build_surface(node.required("surface"), ctx);
    return std::make_unique<PointOnSurface>(name, body, point, std::move(surface));
  };
  t.conformance = ConformanceFixture{
      {true, true, 0},
      {{"a particle in a bowl",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.3, -0.2, 0.13], velocity: "
        "[0.1, 0.5, 0]}\n"
        "joints:\n  - {name: tested, type: point_on_surface, body: p, surface: {type: paraboloid, "
        "a: 1}}\n"},
       {"a rigid body's point on an elliptic bowl",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.5], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: point_on_surface, body: r, point: [0.1, -0.2, 0.05],\n"
        "     surface: {type: paraboloid, a: 0.8, b: 1.7}}\n"}}};
  return t;
}
