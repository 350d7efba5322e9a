#include "surface.hpp"

#include <cmath>
#include <sstream>

#include "hamilton/errors.hpp"
#include "model/component_registry.hpp"
#include "model/field_readers.hpp"
#include "surface_yaml.hpp"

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

GraphSurface::Graph Paraboloid::graph(double x, double y) const {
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

namespace hamilton {
namespace {

std::shared_ptr<const Surface> build_paraboloid(YamlMap& node, const BuildContext&) {
  const double a = node.required("a").number();  // 1/m
  auto b_field = node.optional("b");
  const double b = b_field ? b_field->number() : a;
  return std::make_shared<Paraboloid>(a, b);
}

std::shared_ptr<const Surface> build_ellipsoid(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  const double a = node.required("a").positive_number();              // m
  auto b_field = node.optional("b");
  auto c_field = node.optional("c");
  const double b = b_field ? b_field->positive_number() : a;
  const double c = c_field ? c_field->positive_number() : a;
  return std::make_shared<Quadric>(Quadric::ellipsoid(centre, Vector3(a, b, c)));
}

std::shared_ptr<const Surface> build_sphere(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  const double r = node.required("radius").positive_number();         // m
  return std::make_shared<Quadric>(Quadric::sphere(centre, r));
}

std::shared_ptr<const Surface> build_plane(YamlMap& node, const BuildContext&) {
  const Vector3 point = vector_or(node, "point", Vector3::Zero());  // m
  const YamlField normal = node.required("normal");
  const Vector3 n = normal.vector3();
  if (n.norm() == 0.0) normal.fail("must be a non-zero vector");
  return std::make_shared<Quadric>(Quadric::plane(point, n));
}

std::shared_ptr<const Surface> build_cylinder(YamlMap& node, const BuildContext&) {
  const Vector3 point = vector_or(node, "point", Vector3::Zero());  // m, on the axis
  const YamlField axis = node.required("axis");
  const Vector3 u = axis.vector3();
  if (u.norm() == 0.0) axis.fail("must be a non-zero vector");
  const double r = node.required("radius").positive_number();  // m
  return std::make_shared<Quadric>(Quadric::cylinder(point, u, r));
}

std::shared_ptr<const Surface> build_torus(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  auto axis_field = node.optional("axis");
  const Vector3 u = axis_field ? axis_field->vector3() : Vector3::UnitZ();
  if (axis_field && u.norm() == 0.0) axis_field->fail("must be a non-zero vector");
  const double R = node.required("major_radius").positive_number();  // m
  const YamlField minor = node.required("minor_radius");
  const double r = minor.positive_number();  // m
  if (!(r < R)) {
    std::ostringstream s;
    s << "must be less than major_radius " << R
      << " (a ring torus; horn and spindle tori have singular points), got " << minor.describe();
    minor.fail(s.str());
  }
  return std::make_shared<Torus>(centre, u, R, r);
}

}  // namespace

ComponentType surface_type(std::string summary, std::vector<FieldSpec> fields, SurfaceBuilder build,
                           bool quadratic, const std::string& surface, const Vector3& near) {
  ComponentType t;
  t.summary = std::move(summary);
  t.fields = std::move(fields);
  t.build_surface = std::move(build);
  std::ostringstream p;
  p << "[" << near.x() << ", " << near.y() << ", " << near.z() << "]";
  t.conformance = ConformanceFixture{
      {quadratic, quadratic, 0},  // a quadric's point_on_surface row has a constant Hessian
      {{"a particle on it",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: " + p.str() +
            ", velocity: [0.3, -0.2, 0.1]}\n"
            "joints:\n  - {name: tested, type: point_on_surface, body: p, surface: " +
            surface + "}\n"}}};
  return t;
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(surface, paraboloid) {
  using namespace hamilton;
  return surface_type(
      "z = (a x^2 + b y^2) / 2: the bowl",
      {{"a", "1/m", "", "curvature along x"}, {"b", "1/m", "a", "curvature along y"}},
      build_paraboloid, true, "{type: paraboloid, a: 1.2, b: 0.7}", Vector3(0.3, -0.4, 0.11));
}

HAMILTON_COMPONENT_TYPE(surface, ellipsoid) {
  using namespace hamilton;
  return surface_type("an ellipsoid with semi-axes a, b, c along x, y, z",
                      {{"centre", "m", "[0, 0, 0]", ""},
                       {"a", "m", "", "semi-axis along x"},
                       {"b", "m", "a", "semi-axis along y"},
                       {"c", "m", "a", "semi-axis along z"}},
                      build_ellipsoid, true,
                      "{type: ellipsoid, centre: [0.1, 0, 0], a: 1, b: 0.7, c: 0.5}",
                      Vector3(0.6, 0.4, -0.3));
}

HAMILTON_COMPONENT_TYPE(surface, sphere) {
  using namespace hamilton;
  return surface_type(
      "a sphere", {{"centre", "m", "[0, 0, 0]", ""}, {"radius", "m", "", "positive"}}, build_sphere,
      true, "{type: sphere, centre: [0, 0.1, 0], radius: 0.8}", Vector3(0.4, 0.5, -0.5));
}

HAMILTON_COMPONENT_TYPE(surface, plane) {
  using namespace hamilton;
  return surface_type(
      "a plane through a point with a normal",
      {{"point", "m", "[0, 0, 0]", "on the plane"}, {"normal", "", "", "non-zero"}}, build_plane,
      true, "{type: plane, point: [0, 0, 0.1], normal: [0.2, -0.3, 1]}", Vector3(0.3, 0.2, 0.1));
}

HAMILTON_COMPONENT_TYPE(surface, cylinder) {
  using namespace hamilton;
  return surface_type("a circular cylinder about an axis",
                      {{"point", "m", "[0, 0, 0]", "on the axis"},
                       {"axis", "", "", "non-zero"},
                       {"radius", "m", "", "positive"}},
                      build_cylinder, true, "{type: cylinder, axis: [0.1, 0.2, 1], radius: 0.5}",
                      Vector3(0.5, 0.05, 0.3));
}

HAMILTON_COMPONENT_TYPE(surface, torus) {
  using namespace hamilton;
  return surface_type("a ring torus (not quadratic: the discrete gradient of its quartic)",
                      {{"centre", "m", "[0, 0, 0]", ""},
                       {"axis", "", "[0, 0, 1]", "of symmetry"},
                       {"major_radius", "m", "", "centre to tube centre"},
                       {"minor_radius", "m", "", "tube radius, less than major_radius"}},
                      build_torus, false,
                      "{type: torus, axis: [0, 0.2, 1], major_radius: 1, minor_radius: 0.3}",
                      Vector3(1.2, 0.3, 0.1));
}
