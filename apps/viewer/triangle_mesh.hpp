#pragma once
// A triangle mesh as the player draws it: vertex positions (m, in the frame
// it belongs to) and three vertex indices per triangle.

#include <cstdint>
#include <vector>

namespace hamilton::viewer {

struct TriangleMesh {
  std::vector<double> positions;       ///< x, y, z per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle
  bool empty() const { return indices.empty(); }
};

}  // namespace hamilton::viewer
