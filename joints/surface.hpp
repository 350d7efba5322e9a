#pragma once
// Implicit surfaces F(x) = 0 in world coordinates, for point-on-surface joints.
// A surface that is also a graph z = f(x, y) (F = z - f) says so, which is
// what the minimal-coordinate ("implicit") scheme needs.
//
// Quadrics (paraboloid, ellipsoid, sphere, plane, circular cylinder) have F
// at most quadratic in x; since x = B q is linear in q, the joint's row is
// quadratic in q and the midpoint gradient is an exact discrete gradient.
// Other surfaces (the torus) are not quadratic: the joint then uses the
// Gonzalez discrete gradient (hamilton/discrete_gradient.hpp).
//
// Scaling: the new surfaces write F so that near the surface it is about the
// signed distance in m (exactly so for the plane, to first order for the
// sphere, cylinder and, within a factor 1 +- r/R, the torus); the level set
// F = 0 is what matters, the scale only sets the units of the constraint
// value and its multiplier. The paraboloid keeps F = z - a x^2 - b y^2.

#include <memory>
#include <string>

#include "hamilton/graph_surface.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

class Surface {
 public:
  virtual ~Surface() = default;
  /// One line for messages and `check`, e.g. "paraboloid z = (x^2 + y^2) / (2 a), a = 1 m".
  virtual std::string describe() const = 0;
  /// f(x) at a world point x (m); the surface is f = 0.
  virtual double value(const Vector3& x) const = 0;
  /// df/dx at x.
  virtual Vector3 gradient(const Vector3& x) const = 0;
  /// d2f/dx2 at x.
  virtual Matrix3 hessian(const Vector3& x) const = 0;
  /// True when F is at most quadratic: the midpoint gradient is then exact.
  virtual bool is_quadratic() const = 0;
  /// For a non-quadratic F, the length over which its curvature changes (m):
  /// the Gonzalez discrete gradient falls back to the midpoint gradient for
  /// point steps below cbrt(eps) times it. Unused for quadrics.
  virtual double length_scale() const { return 1.0; }

  /// Its graph form z = f(x, y), F(x) = z - f(x, y), when it has one (the
  /// minimal-coordinate baselines need one); nullptr otherwise.
  virtual const GraphSurface* as_graph() const { return nullptr; }
};

/// z = a x^2 + b y^2 (a = b: the paper's circular bowl), vertex at the origin.
class Paraboloid final : public Surface, public GraphSurface {
 public:
  Paraboloid(double a, double b) : a_(a), b_(b) {}
  double a() const { return a_; }
  double b() const { return b_; }

  std::string describe() const override;
  double value(const Vector3& x) const override {
    return x.z() - a_ * x.x() * x.x() - b_ * x.y() * x.y();
  }
  Vector3 gradient(const Vector3& x) const override {
    return {-2 * a_ * x.x(), -2 * b_ * x.y(), 1.0};
  }
  Matrix3 hessian(const Vector3&) const override;
  bool is_quadratic() const override { return true; }
  const GraphSurface* as_graph() const override { return this; }
  Graph graph(double x, double y) const override;

 private:
  double a_, b_;
};

/// A quadric written about an origin o (so that a surface far from the world
/// origin loses no accuracy to cancellation): with y = x - o,
///   F(x) = y^T A y + b . y + c,  grad F = 2 A y + b,  hess F = 2 A  (A symmetric).
/// The factories build the ellipsoid, sphere, plane and circular cylinder and
/// throw ModelError for degenerate parameters.
class Quadric final : public Surface {
 public:
  Quadric(std::string description, const Vector3& origin, const Matrix3& A, const Vector3& b,
          double c);

  /// ((x-p)_x/a)^2 + ((x-p)_y/b)^2 + ((x-p)_z/c)^2 = 1, axes along the world
  /// axes; semi-axes > 0 (m). F = L/2 (sum (y_i/a_i)^2 - 1), L = (a b c)^(1/3).
  static Quadric ellipsoid(const Vector3& centre, const Vector3& semi_axes);
  /// |x - p| = r, r > 0: the ellipsoid with a = b = c = r, F = (|y|^2 - r^2)/(2r).
  static Quadric sphere(const Vector3& centre, double radius);
  /// n . (x - p) = 0 with n normalized (n != 0): F is the signed distance.
  static Quadric plane(const Vector3& point, const Vector3& normal);
  /// Distance r > 0 from the axis through p along u (u != 0, normalized):
  /// F = (|y|^2 - (u . y)^2 - r^2)/(2r).
  static Quadric cylinder(const Vector3& axis_point, const Vector3& axis, double radius);

  std::string describe() const override { return description_; }
  double value(const Vector3& x) const override;
  Vector3 gradient(const Vector3& x) const override;
  Matrix3 hessian(const Vector3&) const override { return 2.0 * A_; }
  bool is_quadratic() const override { return true; }

 private:
  std::string description_;
  Vector3 origin_;
  Matrix3 A_;
  Vector3 b_;
  double c_;
};

/// A ring torus: the points at distance r from the circle of radius R about
/// the axis u through the centre p, 0 < r < R (m). With y = x - p,
/// s = |y|^2 + R^2 - r^2 and rho^2 = |y|^2 - (u . y)^2 (squared distance from
/// the axis),
///   F = (s^2 - 4 R^2 rho^2) / (8 R^2 r)   (quartic: not quadratic),
///   grad F = (4 s y - 8 R^2 P y) / (8 R^2 r),            P = I - u u^T,
///   hess F = (8 y y^T + 4 s I - 8 R^2 P) / (8 R^2 r).
/// Its gradient vanishes only off the surface (on the centre circle and at p).
class Torus final : public Surface {
 public:
  Torus(const Vector3& centre, const Vector3& axis, double major_radius, double minor_radius);

  std::string describe() const override;
  double value(const Vector3& x) const override;
  Vector3 gradient(const Vector3& x) const override;
  Matrix3 hessian(const Vector3& x) const override;
  bool is_quadratic() const override { return false; }
  /// The tube radius: the shortest length over which F's curvature changes.
  double length_scale() const override { return r_; }

 private:
  Vector3 centre_;
  Vector3 axis_;  ///< unit
  double R_, r_;
  double scale_;  ///< 1 / (8 R^2 r)
};

}  // namespace hamilton
