#pragma once
// Reads a mesh file (STL, OBJ, COLLADA and what else assimp knows) into one
// triangle mesh: every node's transform applied, scaled per axis. Geometry
// only; materials and textures are not read.

#include <string>

#include "hamilton/types.hpp"
#include "triangle_mesh.hpp"

namespace hamilton::viewer {

// An empty mesh when the file cannot be read; `error` then says why.
TriangleMesh read_mesh(const std::string& path, const Vector3& scale, std::string& error);

}  // namespace hamilton::viewer
