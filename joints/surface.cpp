#include "surface.hpp"

#include <sstream>

namespace hamilton {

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

}  // namespace hamilton
