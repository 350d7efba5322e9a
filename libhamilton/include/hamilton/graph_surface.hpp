#pragma once
// A surface that is a graph z = f(x, y), seen through f: what the
// minimal-coordinate baselines (the implicit scheme, CVODE's minimal form)
// need of a surface. Joint surfaces that have a graph form provide it
// (joints/surface.hpp, Surface::as_graph()); the core knows no surface type.

#include <Eigen/Core>

namespace hamilton {

class GraphSurface {
 public:
  /// f and its derivatives at a point (x, y) (m).
  struct Graph {
    double f = 0.0;
    Eigen::Vector2d grad = Eigen::Vector2d::Zero();  ///< df/d(x, y)
    Eigen::Matrix2d hess = Eigen::Matrix2d::Zero();  ///< d2f/d(x, y)2
  };
  virtual ~GraphSurface() = default;
  /// f(x, y) and its first and second derivatives.
  virtual Graph graph(double x, double y) const = 0;
  /// True when the surface is a quadric: f's Hessian is then constant.
  virtual bool is_quadratic() const = 0;
};

}  // namespace hamilton
