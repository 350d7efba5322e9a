#pragma once
// Implicit surfaces F(x) = 0 in world coordinates, for point-on-surface joints.
// A surface that is also a graph z = f(x, y) (F = z - f) says so, which is
// what the minimal-coordinate ("implicit") scheme needs.

#include <memory>
#include <string>

#include "hamilton/types.hpp"

namespace hamilton {

class Surface {
 public:
  virtual ~Surface() = default;
  virtual std::string describe() const = 0;
  virtual double value(const Vector3& x) const = 0;
  virtual Vector3 gradient(const Vector3& x) const = 0;
  virtual Matrix3 hessian(const Vector3& x) const = 0;
  // True when F is at most quadratic: the midpoint gradient is then exact.
  virtual bool is_quadratic() const = 0;

  // Graph form z = f(x, y), when the surface has one: F(x) = z - f(x, y).
  struct Graph {
    double f;
    Eigen::Vector2d grad;  // df/d(x, y)
    Eigen::Matrix2d hess;  // d2f/d(x, y)2
  };
  virtual bool is_graph() const { return false; }
  virtual Graph graph(double, double) const { return {}; }
};

// z = a x^2 + b y^2 (a = b: the paper's circular bowl), vertex at the origin.
class Paraboloid final : public Surface {
 public:
  Paraboloid(double a, double b) : a_(a), b_(b) {}
  double a() const { return a_; }
  double b() const { return b_; }

  std::string describe() const override;
  double value(const Vector3& x) const override { return x.z() - a_ * x.x() * x.x() - b_ * x.y() * x.y(); }
  Vector3 gradient(const Vector3& x) const override { return {-2 * a_ * x.x(), -2 * b_ * x.y(), 1.0}; }
  Matrix3 hessian(const Vector3&) const override;
  bool is_quadratic() const override { return true; }
  bool is_graph() const override { return true; }
  Graph graph(double x, double y) const override;

 private:
  double a_, b_;
};

}  // namespace hamilton
