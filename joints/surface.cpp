#include "surface.hpp"

#include <cmath>
#include <sstream>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

std::string vec(const Vector3& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

void require_positive(double x, const char* what) {
  if (!(std::isfinite(x) && x > 0.0)) {
    std::ostringstream s;
    s << what << " must be positive (m), got " << x;
    throw ModelError(s.str());
  }
}

Vector3 unit(const Vector3& v, const char* what) {
  const double n = v.norm();
  if (!(std::isfinite(n) && n > 0.0)) {
    std::ostringstream s;
    s << what << " must be a non-zero vector, got " << vec(v);
    throw ModelError(s.str());
  }
  return v / n;
}

}  // namespace

// ------------------------------------------------------------- Paraboloid

std::string Paraboloid::describe() const {
  std::ostringstream s;
  s << "paraboloid z = " << a_ << " x^2 + " << b_ << " y^2";
  return s.str();
}

Matrix3 Paraboloid::hessian(const Vector3&) const {
  Matrix3 H = Matrix3::Zero();
  H(0, 0) = -2 * a_;
  H(1, 1) = -2 * b_;
  return H;
}

Surface::Graph Paraboloid::graph(double x, double y) const {
  Graph g;
  g.f = a_ * x * x + b_ * y * y;
  g.grad = {2 * a_ * x, 2 * b_ * y};
  g.hess << 2 * a_, 0, 0, 2 * b_;
  return g;
}

// ---------------------------------------------------------------- Quadric

Quadric::Quadric(std::string description, const Vector3& origin, const Matrix3& A, const Vector3& b,
                 double c)
    : description_(std::move(description)),
      origin_(origin),
      A_(0.5 * (A + A.transpose())),
      b_(b),
      c_(c) {}

double Quadric::value(const Vector3& x) const {
  const Vector3 y = x - origin_;
  return y.dot(A_ * y) + b_.dot(y) + c_;
}

Vector3 Quadric::gradient(const Vector3& x) const { return 2.0 * (A_ * (x - origin_)) + b_; }

Quadric Quadric::ellipsoid(const Vector3& centre, const Vector3& semi_axes) {
  require_positive(semi_axes.x(), "semi-axis a");
  require_positive(semi_axes.y(), "semi-axis b");
  require_positive(semi_axes.z(), "semi-axis c");
  const double L = std::cbrt(semi_axes.prod());
  const Matrix3 A = (0.5 * L * semi_axes.array().square().inverse()).matrix().asDiagonal();
  std::ostringstream s;
  s << "ellipsoid centre " << vec(centre) << " semi-axes " << vec(semi_axes);
  return Quadric(s.str(), centre, A, Vector3::Zero(), -0.5 * L);
}

Quadric Quadric::sphere(const Vector3& centre, double radius) {
  require_positive(radius, "radius");
  std::ostringstream s;
  s << "sphere centre " << vec(centre) << " radius " << radius;
  return Quadric(s.str(), centre, Matrix3::Identity() / (2.0 * radius), Vector3::Zero(),
                 -0.5 * radius);
}

Quadric Quadric::plane(const Vector3& point, const Vector3& normal) {
  const Vector3 n = unit(normal, "normal");
  std::ostringstream s;
  s << "plane through " << vec(point) << " normal " << vec(n);
  return Quadric(s.str(), point, Matrix3::Zero(), n, 0.0);
}

Quadric Quadric::cylinder(const Vector3& axis_point, const Vector3& axis, double radius) {
  require_positive(radius, "radius");
  const Vector3 u = unit(axis, "axis");
  std::ostringstream s;
  s << "cylinder axis through " << vec(axis_point) << " along " << vec(u) << " radius " << radius;
  const Matrix3 P = Matrix3::Identity() - u * u.transpose();
  return Quadric(s.str(), axis_point, P / (2.0 * radius), Vector3::Zero(), -0.5 * radius);
}

// ------------------------------------------------------------------ Torus

Torus::Torus(const Vector3& centre, const Vector3& axis, double major_radius, double minor_radius)
    : centre_(centre), axis_(unit(axis, "axis")), R_(major_radius), r_(minor_radius) {
  require_positive(major_radius, "major radius");
  require_positive(minor_radius, "minor radius");
  if (!(minor_radius < major_radius)) {
    std::ostringstream s;
    s << "minor radius " << minor_radius << " must be less than major radius " << major_radius
      << " (a ring torus; horn and spindle tori have singular points)";
    throw ModelError(s.str());
  }
  scale_ = 1.0 / (8.0 * R_ * R_ * r_);
}

std::string Torus::describe() const {
  std::ostringstream s;
  s << "torus centre " << vec(centre_) << " axis " << vec(axis_) << " radii " << R_ << ", " << r_;
  return s.str();
}

double Torus::value(const Vector3& x) const {
  const Vector3 y = x - centre_;
  const double yy = y.squaredNorm();
  const double uy = axis_.dot(y);
  const double s = yy + R_ * R_ - r_ * r_;
  return scale_ * (s * s - 4.0 * R_ * R_ * (yy - uy * uy));
}

Vector3 Torus::gradient(const Vector3& x) const {
  const Vector3 y = x - centre_;
  const double s = y.squaredNorm() + R_ * R_ - r_ * r_;
  const Vector3 Py = y - axis_.dot(y) * axis_;
  return scale_ * (4.0 * s * y - 8.0 * R_ * R_ * Py);
}

Matrix3 Torus::hessian(const Vector3& x) const {
  const Vector3 y = x - centre_;
  const double s = y.squaredNorm() + R_ * R_ - r_ * r_;
  const Matrix3 P = Matrix3::Identity() - axis_ * axis_.transpose();
  return scale_ * (8.0 * y * y.transpose() + 4.0 * s * Matrix3::Identity() - 8.0 * R_ * R_ * P);
}

}  // namespace hamilton
