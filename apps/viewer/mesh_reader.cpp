#include "mesh_reader.hpp"

#ifdef HAMILTON_HAVE_ASSIMP
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#endif

namespace hamilton::viewer {

#ifdef HAMILTON_HAVE_ASSIMP
TriangleMesh read_mesh(const std::string& path, const Vector3& scale, std::string& error) {
  Assimp::Importer importer;
  // Node transforms baked into the vertices (COLLADA files carry them), all
  // faces triangles, shared vertices merged.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  TriangleMesh out;
  if (!scene || !scene->mRootNode) {
    error = importer.GetErrorString();
    return out;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(out.positions.size() / 3);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.positions.push_back(scale.x() * double(p.x));
      out.positions.push_back(scale.y() * double(p.y));
      out.positions.push_back(scale.z() * double(p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (out.empty()) error = "it holds no triangles";
  return out;
}
#else
TriangleMesh read_mesh(const std::string&, const Vector3&, std::string& error) {
  error =
      "this multibody-sim was built without assimp (libassimp-dev; scripts/setup.sh installs it)";
  return {};
}
#endif

}  // namespace hamilton::viewer
