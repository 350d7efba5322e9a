#include "point_on_surface.hpp"

#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

PointOnSurface::PointOnSurface(std::string name, const Body& body, const Vector3& point_B,
                               std::shared_ptr<const Surface> surface)
    : Constraint(std::move(name), {&body}), B_(body.point_map(point_B)),
      surface_(std::move(surface)) {
  if (B_.cols() > 12) throw ModelError("joint '" + this->name() + "': body has too many coordinates");
  if (!surface_) throw ModelError("joint '" + this->name() + "': no surface given");
  if (!surface_->is_quadratic())
    throw ModelError("joint '" + this->name() +
                     "': non-quadratic surfaces need a discrete gradient (not yet available)");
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

void PointOnSurface::acceleration_bias(const VectorView& q, const VectorView& v, double,
                                       VectorOut bias) const {
  const Vector3 xdot = B_ * v;
  const Vector3 x = B_ * q;
  bias[0] = xdot.dot(surface_->hessian(x) * xdot);
}

}  // namespace hamilton
