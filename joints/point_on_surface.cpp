#include "point_on_surface.hpp"

#include "hamilton/body.hpp"
#include "hamilton/discrete_gradient.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

PointOnSurface::PointOnSurface(std::string name, const Body& body, const Vector3& point_B,
                               std::shared_ptr<const Surface> surface)
    : Constraint(std::move(name), {&body}),
      B_(body.point_map(point_B)),
      surface_(std::move(surface)) {
  if (B_.cols() > 12)
    throw ModelError("joint '" + this->name() + "': body has too many coordinates");
  if (!surface_) throw ModelError("joint '" + this->name() + "': no surface given");
}

std::string PointOnSurface::row_label(int) const { return "on " + surface_->describe(); }

void PointOnSurface::evaluate(const VectorView& q, double, VectorOut g) const {
  g[0] = surface_->value(B_ * q);
}

void PointOnSurface::jacobian(const VectorView& q, double, MatrixOut G) const {
  const Vector3 x = B_ * q;
  G.noalias() = surface_->gradient(x).transpose() * B_;
}

void PointOnSurface::hessian_contract(const VectorView& q, double, const VectorView& mu,
                                      MatrixOut H) const {
  const Vector3 x = B_ * q;
  const PointMap HB = surface_->hessian(x) * B_;
  H.noalias() = mu[0] * (B_.transpose() * HB);
}

void PointOnSurface::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                       MatrixOut Gd) const {
  if (surface_->is_quadratic()) {
    Constraint::discrete_gradient(q1, q2, t, Gd);
    return;
  }
  const Vector3 x1 = B_ * q1, x2 = B_ * q2;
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
  const Vector3 x1 = B_ * q1, x2 = B_ * q2;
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
  const Vector3 xdot = B_ * v;
  const Vector3 x = B_ * q;
  bias[0] = xdot.dot(surface_->hessian(x) * xdot);
}

}  // namespace hamilton
