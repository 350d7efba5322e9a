#pragma once
// A triangle mesh of a joint's surface F(x) = 0 inside a world box, for
// drawing: a graph z = f(x, y) as a height field over the box's x-y
// extent; any other surface by marching tetrahedra on a grid over the box
// (linear interpolation of F along the edges, so the vertices lie on the
// surface to second order in the cell size).

#include "joints/surface.hpp"
#include "triangle_mesh.hpp"

namespace hamilton::viewer {

// `cells`: the grid's cells along the box's longest side.
TriangleMesh mesh_surface(const Surface& surface, const Vector3& lo, const Vector3& hi, int cells);

}  // namespace hamilton::viewer
