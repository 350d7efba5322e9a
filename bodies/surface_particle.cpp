#include "surface_particle.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

SurfaceParticle::SurfaceParticle(double mass, std::shared_ptr<const GraphSurface> surface)
    : mass_(mass), surface_(std::move(surface)) {
  if (!(std::isfinite(mass) && mass > 0.0))
    throw ModelError("surface particle: mass must be positive and finite");
  if (!surface_ || !surface_->is_quadratic())
    throw ModelError("surface particle: the surface must be a quadric graph z = f(x, y)");
  hess_ = surface_->graph(0.0, 0.0).hess;
}

SurfaceParticle::Mat2 SurfaceParticle::inverse_mass(const Vec2& x) const {
  const Vec2 n = surface_->graph(x[0], x[1]).grad;
  const double s = 1.0 / (1.0 + n.squaredNorm());
  return (Mat2::Identity() - s * n * n.transpose()) / mass_;
}

SurfaceParticle::Mat2 SurfaceParticle::mass_matrix(const Vec2& x) const {
  const Vec2 n = surface_->graph(x[0], x[1]).grad;
  return mass_ * (Mat2::Identity() + n * n.transpose());
}

SurfaceParticle::Mat2 SurfaceParticle::inverse_mass_derivative(const Vec2& x, int k) const {
  const Vec2 n = surface_->graph(x[0], x[1]).grad;
  const Vec2 nk = hess_.col(k);  // dn/dx_k
  const double s = 1.0 / (1.0 + n.squaredNorm());
  const double sk = -2.0 * s * s * n.dot(nk);
  return -(sk * n * n.transpose() + s * (nk * n.transpose() + n * nk.transpose())) / mass_;
}

SurfaceParticle::Mat2 SurfaceParticle::inverse_mass_second_derivative(const Vec2& x, int k,
                                                                      int l) const {
  const Vec2 n = surface_->graph(x[0], x[1]).grad;
  const Vec2 nk = hess_.col(k);
  const Vec2 nl = hess_.col(l);
  const double s = 1.0 / (1.0 + n.squaredNorm());
  const double sk = -2.0 * s * s * n.dot(nk);
  const double sl = -2.0 * s * s * n.dot(nl);
  // d/dx_l of sk = -2 s^2 (n . n_k); d n_k / dx_l = 0 for a quadric.
  const double skl = -4.0 * s * sl * n.dot(nk) - 2.0 * s * s * nl.dot(nk);
  return -(skl * n * n.transpose() + sk * (nl * n.transpose() + n * nl.transpose()) +
           sl * (nk * n.transpose() + n * nk.transpose()) +
           s * (nk * nl.transpose() + nl * nk.transpose())) /
         mass_;
}

Vector3 SurfaceParticle::position(const Vec2& x) const {
  return {x[0], x[1], surface_->graph(x[0], x[1]).f};
}

Vector3 SurfaceParticle::velocity(const Vec2& x, const Vec2& u) const {
  const Vec2 n = surface_->graph(x[0], x[1]).grad;
  return {u[0], u[1], n.dot(u)};
}

Eigen::Matrix<double, 3, 2> SurfaceParticle::embedding_jacobian(const Vec2& x) const {
  Eigen::Matrix<double, 3, 2> J;
  J.topRows<2>().setIdentity();
  J.row(2) = surface_->graph(x[0], x[1]).grad.transpose();
  return J;
}

}  // namespace hamilton
