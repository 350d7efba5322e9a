#include "offset_surface.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>

namespace hamilton {

OffsetSurface::OffsetSurface(std::shared_ptr<const Surface> base, double offset)
    : base_(std::move(base)), offset_(offset) {}

std::string OffsetSurface::describe() const {
  std::ostringstream s;
  s << "the points at distance " << offset_ << " m from " << base_->describe();
  return s.str();
}

OffsetSurface::Foot OffsetSurface::foot(const Vector3& x) const {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Vector3 p = x;
  double lambda = 0.0;
  const double tolerance = 8.0 * eps * (1.0 + x.cwiseAbs().maxCoeff());
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < kMaxIterations; ++it) {
    const Vector3 g = base_->gradient(p);
    Eigen::Matrix4d K;
    K.topLeftCorner<3, 3>() = Matrix3::Identity() + lambda * base_->hessian(p);
    K.topRightCorner<3, 1>() = g;
    K.bottomLeftCorner<1, 3>() = g.transpose();
    K(3, 3) = 0.0;
    Eigen::Vector4d r;
    r.head<3>() = p - x + lambda * g;
    r[3] = base_->value(p);
    const Eigen::Vector4d step = K.partialPivLu().solve(-r);
    p += step.head<3>();
    lambda += step[3];
    const double size = step.head<3>().cwiseAbs().maxCoeff();
    // Converged: the step at round-off, or no longer shrinking once near it.
    if (size <= tolerance || (size >= last && size <= 1e3 * tolerance)) break;
    last = size;
  }
  Foot f;
  f.point = p;
  f.normal = base_->gradient(p).normalized();
  f.distance = f.normal.dot(x - p);
  return f;
}

Matrix3 OffsetSurface::distance_hessian(const Foot& f) const {
  const Matrix3 P = Matrix3::Identity() - f.normal * f.normal.transpose();
  const Matrix3 shape = P * base_->hessian(f.point) * P / base_->gradient(f.point).norm();
  const Matrix3 H = shape * (Matrix3::Identity() + f.distance * shape).inverse();
  return 0.5 * (H + H.transpose());  // symmetric exactly (K and its resolvent commute)
}

}  // namespace hamilton
